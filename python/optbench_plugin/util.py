"""Helpers shared by the adapters: JSON-safe configurations, clipping, parameters."""

import math
import numbers
import random
import re
import sys

from .errors import InvalidParams

_ADDRESS = re.compile(r" at 0x[0-9a-fA-F]+")


def _qualified(obj):
    module = getattr(obj, "__module__", None)
    name = getattr(obj, "__qualname__", None) or getattr(obj, "__name__", None)
    if name is None:
        return _ADDRESS.sub("", repr(obj))
    return "%s.%s" % (module, name) if module else name


def json_safe(value):
    """Return ``value`` as plain JSON data, deterministically.

    Mappings become dicts with string keys in sorted order, sequences and
    arrays (anything with ``tolist``) lists, numpy scalars Python numbers,
    non-finite floats the strings ``"inf"``, ``"-inf"`` and ``"nan"``, classes
    ``"<class module.name>"``, other callables ``"<callable module.name>"`` and
    anything else its ``repr`` without memory addresses.
    """
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        value = float(value)
        return value if math.isfinite(value) else repr(value)
    if isinstance(value, dict):
        items = ((str(k), json_safe(v)) for k, v in value.items())
        return dict(sorted(items, key=lambda kv: kv[0]))
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if isinstance(value, (set, frozenset)):
        return sorted((json_safe(v) for v in value), key=repr)
    if isinstance(value, type):
        return "<class %s>" % _qualified(value)
    if callable(value):
        return "<callable %s>" % _qualified(value)
    if hasattr(value, "tolist"):
        return json_safe(value.tolist())
    return _ADDRESS.sub("", repr(value))


def clip(point, lower, upper):
    """Return ``point`` as a list of floats clipped into ``[lower, upper]``.

    Maps such as ``lo + u * (hi - lo)`` can round one ulp past a bound; the
    clipped point is the one sent and evaluated. NaN passes through, so that
    the base class reports it.
    """
    return [min(max(float(v), lo), hi) for v, lo, hi in zip(point, lower, upper)]


def choice(params, name, allowed):
    """Return ``params[name]`` if it is one of ``allowed``, else raise InvalidParams."""
    value = params[name]
    if value not in allowed:
        from .session import did_you_mean

        raise InvalidParams(
            "%s must be one of %s, not %r%s"
            % (name, ", ".join(map(repr, allowed)), value, did_you_mean(value, allowed))
        )
    return value


def integer(params, name, minimum, allow_none=False):
    """Return ``params[name]`` as an int ``>= minimum`` (or None if allowed)."""
    value = params[name]
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        what = "an integer >= %d" % minimum + (" or null" if allow_none else "")
        raise InvalidParams("%s must be %s, not %r" % (name, what, value))
    return value


def real(params, name, minimum=None, maximum=None, positive=False):
    """Return ``params[name]`` as a finite float within the given limits."""
    value = params[name]
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    if ok:
        value = float(value)
        ok = (
            (minimum is None or value >= minimum)
            and (maximum is None or value <= maximum)
            and (not positive or value > 0)
        )
    if not ok:
        limits = []
        if positive:
            limits.append("> 0")
        if minimum is not None:
            limits.append(">= %r" % minimum)
        if maximum is not None:
            limits.append("<= %r" % maximum)
        raise InvalidParams(
            "%s must be a finite number%s, not %r"
            % (name, (" " + " and ".join(limits)) if limits else "", params[name])
        )
    return value


def keyword_options(params, owner, known, fixed):
    """``params["options"]`` as a dict of keyword arguments of ``owner`` (its name, for
    the messages): none of ``fixed`` (those the adapter sets), each among ``known``
    (an unknown one is named with the nearest), else InvalidParams."""
    from .session import did_you_mean

    options = params["options"]
    if not isinstance(options, dict):
        raise InvalidParams("options must be an object of %s arguments, not %r" % (owner, options))
    given = sorted(set(options) & set(fixed))
    if given:
        raise InvalidParams("options may not set %s: the adapter sets them" % ", ".join(given))
    allowed = sorted(set(known) - set(fixed))
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise InvalidParams("%s takes no argument %s%s"
                            % (owner, ", ".join(unknown), did_you_mean(unknown[0], allowed)))
    return options


def seed_everything(seed32, import_numpy=True):
    """Seed Python's ``random`` and numpy's global generator with ``seed32``.

    numpy is seeded if it is importable (``import_numpy=True``) or, with
    ``import_numpy=False``, only if it is already imported: the base classes
    seed that way before every ``start``, so that a plugin that does not use
    numpy does not pay for importing it.
    """
    random.seed(seed32)
    numpy = sys.modules.get("numpy")
    if numpy is None and import_numpy:
        try:
            import numpy
        except ImportError:
            numpy = None
    if numpy is not None:
        numpy.random.seed(seed32)
