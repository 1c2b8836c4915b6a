"""What both roles share: parsing a request, ``hello``, errors as replies.

A session turns one request line into exactly one reply line. It never
raises for a bad request or a failing plugin: those become ``error`` replies
(protocol section 5), and the traceback goes to stderr.
"""

import json
import math
import operator
import numbers
import os
import sys
import traceback

from .channel import MAX_LINE, encode
from .errors import InvalidParams, PluginError, Unsupported, one_line
from .packed import unpack
from .typed import check_serves

PLAIN_VAR = "OPTBENCH_PLUGIN_PLAIN"
"""Set to 1 to take no optional protocol feature (plain JSON), whatever optbench offers."""

PROTOCOL_VERSION = 1
"""The one protocol version this package speaks."""

FEATURES = ("packed", "tell_ask")
"""The optional protocol features this package speaks (``docs/protocol.md`` section 1)."""


class HookFailed(PluginError):
    """Plugin code (a subclass's ``start``, ``ask``, ...) raised an exception."""

    kind = "library"


def call_hook(hook_name, function, *args):
    """Call plugin code; a ``PluginError`` passes, any other exception becomes HookFailed."""
    try:
        return function(*args)
    except PluginError:
        raise
    except Exception as e:
        traceback.print_exc(file=sys.stderr)
        raise HookFailed("in %s: %s: %s" % (hook_name, type(e).__name__, e)) from e


def is_real(value):
    """True for an int or float (numpy's too), not a bool."""
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def finite_vector(value, dim, what):
    """Return ``value`` as a list of ``dim`` finite floats, or raise PluginError(internal)."""
    try:
        coords = list(value)
    except TypeError:
        raise PluginError("%s is %r, not a list of numbers" % (what, value)) from None
    if len(coords) != dim:
        raise PluginError("%s has %d coordinates, expected %d" % (what, len(coords), dim))
    # The common case, plain floats, checked at C speed; anything else coordinate by
    # coordinate (numpy scalars, ints, and the error messages).
    if all(type(c) is float for c in coords) and all(map(math.isfinite, coords)):
        return coords
    out = []
    for i, c in enumerate(coords):
        if not is_real(c) or not math.isfinite(c):
            raise PluginError("%s coordinate %d is %r, not a finite number" % (what, i, c))
        out.append(float(c))
    return out


def check_box(lower, upper, what):
    """Raise PluginError(internal) unless ``lower[i] <= upper[i]`` for every i."""
    for i, (lo, hi) in enumerate(zip(lower, upper)):
        if not lo <= hi:
            raise PluginError("%s: lower[%d] = %r > upper[%d] = %r" % (what, i, lo, i, hi))


def check_in_box(point, lower, upper, what):
    """Raise PluginError(internal) if ``point`` leaves the box."""
    if all(map(operator.le, lower, point)) and all(map(operator.le, point, upper)):
        return
    for i, (c, lo, hi) in enumerate(zip(point, lower, upper)):
        if not lo <= c <= hi:
            raise PluginError("%s coordinate %d = %r is outside [%r, %r]" % (what, i, c, lo, hi))


def field(message, name, check, what):
    """Return ``message[name]`` if ``check`` accepts it, else raise PluginError(internal)."""
    if name not in message or not check(message[name]):
        raise PluginError(
            "%s: field %r must be %s, got %r" % (message.get("type"), name, what, message.get(name))
        )
    return message[name]


def nearest(name, allowed):
    """The entry of ``allowed`` closest to ``name`` (same letters in another case first,
    then ``difflib``'s closest match), or None."""
    import difflib

    text = str(name)
    by_case = [a for a in allowed if str(a).lower() == text.lower()]
    if by_case:
        return by_case[0]
    close = difflib.get_close_matches(text, [str(a) for a in allowed], n=1, cutoff=0.6)
    return close[0] if close else None


def did_you_mean(name, allowed):
    """`` (did you mean 'X'?)`` for the nearest valid name, or an empty string."""
    best = nearest(name, allowed)
    return " (did you mean %r?)" % (best,) if best is not None else ""


def module_files(plugin):
    """The source files a plugin runs: this package's modules and the plugin class's own
    module, as absolute paths (``hello.files``, hashed into the plugin's identity)."""
    package = os.path.dirname(os.path.abspath(__file__))
    files = set()
    for root, _, names in os.walk(package):
        files.update(os.path.join(root, n) for n in names if n.endswith(".py"))
    module = sys.modules.get(type(plugin).__module__)
    own = getattr(module, "__file__", None)
    if own:
        files.add(os.path.abspath(own))
    return sorted(files)


def resolve_params(defaults, given):
    """Defaults overridden by ``given``; an unknown key raises InvalidParams."""
    unknown = sorted(set(given) - set(defaults))
    if unknown:
        raise InvalidParams(
            "unknown parameter%s %s%s (allowed: %s)"
            % (
                "s" if len(unknown) > 1 else "",
                ", ".join(map(repr, unknown)),
                did_you_mean(unknown[0], defaults),
                ", ".join(sorted(defaults)) or "none",
            )
        )
    resolved = dict(defaults)
    resolved.update(given)
    return resolved


class Session:
    """One plugin's side of the exchange; subclasses add the role's messages.

    ``respond(line)`` turns one request line into one encoded reply line.

    ``handlers`` maps a message ``type`` (other than ``hello``) to a method
    taking the request and returning the reply.
    """

    role = None
    features = FEATURES
    """The optional features this role can take."""

    def __init__(self, plugin):
        self.plugin = plugin
        self.handlers = {}
        self.taken = frozenset()
        """The optional features taken at ``hello``: offered, known, not turned off."""

    def unpack(self, message, name, what):
        """The floats of the packed field ``name``, or PluginError(internal) naming it."""
        try:
            return unpack(message.get(name), what)
        except ValueError as e:
            raise PluginError(str(e)) from None

    def respond(self, line):
        """Return the encoded reply (one line, bytes) to one request line."""
        try:
            reply = self._dispatch(line)
            try:
                data = encode(reply)
            except (TypeError, ValueError) as e:  # NaN, or an object json cannot write
                raise PluginError("the %s reply is not JSON: %s" % (reply.get("type"), e)) from None
            if len(data) > MAX_LINE:
                raise PluginError("the reply is longer than 64 MiB")
            return data
        except PluginError as e:
            kind, message = e.kind, one_line(e)
        except Exception as e:  # a bug in this package: say so rather than die
            traceback.print_exc(file=sys.stderr)
            kind, message = "internal", one_line("%s: %s" % (type(e).__name__, e))
        sys.stderr.write("optbench_plugin: error(%s): %s\n" % (kind, message))
        sys.stderr.flush()
        return encode({"type": "error", "kind": kind, "message": message})

    def _dispatch(self, line):
        try:
            message = json.loads(line)
        except ValueError as e:
            raise PluginError("request is not JSON: %s" % e) from None
        if not isinstance(message, dict):
            raise PluginError("request is not a JSON object")
        kind = message.get("type")
        if kind == "hello":
            return self.hello(message)
        handler = self.handlers.get(kind)
        if handler is None:
            raise Unsupported("unknown message type %r for a %s plugin" % (kind, self.role))
        return handler(message)

    def hello(self, message):
        """Negotiate the protocol version and the role; reply with the identity."""
        span = message.get("protocol")
        if not (
            isinstance(span, list)
            and len(span) == 2
            and all(isinstance(v, int) and not isinstance(v, bool) for v in span)
        ):
            raise PluginError("hello: field 'protocol' must be [min, max], got %r" % (span,))
        low, high = span
        if not low <= PROTOCOL_VERSION <= high:
            raise Unsupported(
                "plugin speaks %d, optbench supports %d..%d" % (PROTOCOL_VERSION, low, high)
            )
        role = message.get("role", self.role)
        if role != self.role:
            raise PluginError(
                "this plugin is a %s, not a %s" % (self.role, one_line(role, 40)), kind="role"
            )
        offered = message.get("features")
        if not isinstance(offered, list) or os.environ.get(PLAIN_VAR) == "1":
            offered = []
        self.taken = frozenset(f for f in self.features if f in offered)
        plugin = self.plugin
        capabilities = {"reusable": bool(plugin.reusable)}
        if "check" in self.handlers:
            capabilities["check"] = True
        capabilities.update((f, True) for f in sorted(self.taken))
        if self.role == "optimizer":
            capabilities.update(check_serves(getattr(plugin, "serves", None) or {}))
        return {
            "type": "hello",
            "protocol": PROTOCOL_VERSION,
            "name": plugin.name,
            "version": plugin.version,
            "libraries": call_hook("libraries", plugin.libraries),
            "params": plugin.params,
            "capabilities": capabilities,
            "files": module_files(plugin),
        }
