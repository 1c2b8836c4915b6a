"""Turn a callback-driven optimiser into ask/tell with a thread and two queues.

``run(f)`` is any code that minimises ``f`` by calling it, such as
``scipy.optimize.minimize`` or ``differential_evolution``. ``Inverted(run)``
runs it on a daemon thread; each call ``f(x)`` hands ``x`` to ``ask`` and
blocks until ``tell`` hands back its value. The two threads strictly
alternate (one waits while the other runs, ``tell`` returns only once the
worker has asked again or finished), so a run is as deterministic as ``run``.
"""

import math
import queue
import threading


class Stop(BaseException):
    """Raised inside ``f`` to end ``run``; a BaseException, so ``except Exception`` lets it pass."""


_STOP = object()


class Inverted:
    """Ask/tell over ``run(f)``.

    ``ask()`` returns the points of the next call of ``f`` (one point, or with
    ``vectorized=True`` the S columns of the ``(dim, S)`` array that SciPy's
    vectorised functions receive), or ``[]`` once ``run`` has returned. An
    exception raised by ``run`` is re-raised by the next ``ask``. ``tell(values)``
    answers the call (one value per point; ``f`` returns a float, or with
    ``vectorized`` a list of floats). ``stop()`` raises ``Stop`` inside ``f``
    and joins the thread; the thread is a daemon, so a library that swallows
    even ``Stop`` cannot keep the process alive.
    """

    def __init__(self, run, vectorized=False):
        self._run = run
        self._vectorized = vectorized
        self._to_main = queue.Queue(1)
        self._to_worker = queue.Queue(1)
        self._thread = threading.Thread(target=self._body, name="optbench-inverted", daemon=True)
        self._next = None  # what the worker last handed over: ("points"|"done"|"error", payload)
        self._waiting = False  # points were asked and are not told yet
        self._stopping = False

    def _f(self, x):
        if self._stopping:
            raise Stop
        if self._vectorized:
            points = [[float(v) for v in column] for column in zip(*x)]
        else:
            points = [[float(v) for v in x]]
        self._to_main.put(("points", points))
        values = self._to_worker.get()
        if values is _STOP:
            raise Stop
        return list(values) if self._vectorized else values[0]

    def _body(self):
        try:
            self._run(self._f)
        except Stop:
            self._to_main.put(("done", None))
        except BaseException as e:  # kept for ask, which re-raises it
            self._to_main.put(("error", e))
        else:
            self._to_main.put(("done", None))

    def ask(self):
        """Return the points of the pending call of ``f``, or ``[]`` if ``run`` returned."""
        if self._waiting:
            raise RuntimeError("Inverted.ask: the last points were not told")
        if self._next is None:
            self._thread.start()
            self._next = self._to_main.get()
        kind, payload = self._next
        if kind == "error":
            raise payload
        if kind == "done":
            return []
        self._waiting = True
        return payload

    def tell(self, values):
        """Answer the pending call of ``f``; wait until the worker asks again or ends.

        ``None`` and non-finite values are passed as ``inf``.
        """
        if not self._waiting:
            raise RuntimeError("Inverted.tell: nothing was asked")
        self._waiting = False
        self._to_worker.put([
            math.inf if v is None or not math.isfinite(v) else float(v) for v in values
        ])
        self._next = self._to_main.get()

    def stop(self, timeout=5.0):
        """End ``run`` (``Stop`` is raised in the pending ``f``) and join the thread.

        Returns True if the thread ended within ``timeout`` seconds.
        """
        self._stopping = True
        if self._next is None:  # never started
            return True
        if self._next[0] == "points":
            self._to_worker.put(_STOP)
            try:
                self._next = self._to_main.get(timeout=timeout)
            except queue.Empty:  # run swallows Stop and does not call f again
                return False
        self._waiting = False
        self._thread.join(timeout)
        return not self._thread.is_alive()
