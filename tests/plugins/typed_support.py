"""Shared by the typed test plugins (tests/typed_plugins.rs): with
$OPTBENCH_TEST_REQUESTS set, every request line is appended there as it came."""

import os

from optbench_plugin.session import Session


def log_requests():
    """Wrap ``Session.respond`` so that each request line is appended to the log."""
    path = os.environ.get("OPTBENCH_TEST_REQUESTS")
    if not path:
        return
    respond = Session.respond

    def logged(self, line):
        text = line.decode() if isinstance(line, bytes) else line
        with open(path, "a") as f:
            f.write(text if text.endswith("\n") else text + "\n")
        return respond(self, line)

    Session.respond = logged
