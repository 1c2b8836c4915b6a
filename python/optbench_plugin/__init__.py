"""optbench_plugin: serve Python optimisers and problems to optbench.

optbench starts a plugin as a child process and speaks the protocol of
``docs/protocol.md`` (version 1) with it on descriptors 3 and 4. Subclass
``Optimizer`` (ask/tell) or ``Problem``, or wrap a function with
``function_problem``, and call ``main(instance)`` when the module is run::

    from optbench_plugin import Optimizer, main

    class MyOptimizer(Optimizer):
        ...

    if __name__ == "__main__":
        main(MyOptimizer())

``python -m optbench_plugin.selftest my_module`` checks the result as
``optbench plugin check`` would.
"""

__version__ = "0.1.0"

from .errors import InvalidParams, PluginError, Unsupported
from .optimizer import Optimizer
from .problem import Problem, function_problem
from .serve import main, serve
from .util import seed_everything

__all__ = [
    "InvalidParams",
    "Optimizer",
    "PluginError",
    "Problem",
    "Unsupported",
    "function_problem",
    "main",
    "seed_everything",
    "serve",
]
