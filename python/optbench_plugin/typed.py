"""Typed variables and problem forms (protocol: ``start.domains``, ``start.form``,
``defined.domains``, ``defined.form``, ``hello.capabilities``).

A variable's domain is, as on the wire, ``"continuous"``, ``"integer"`` (its bounds
integral) or ``{"categorical": [label, ...]}`` (coded ``0 .. n - 1``, bounds
``[0, n - 1]``). A form is ``{"objectives": m, "constraints": k, "noisy": bool}``
(defaults 1, 0, False). What an optimiser serves is its ``serves`` dict: ``integer``,
``categorical``, ``constraints``, ``noise`` (bools) and ``objectives`` (the most it
optimises, default 1).
"""

import math

from .errors import PluginError

CONTINUOUS = "continuous"
INTEGER = "integer"

SINGLE = {"objectives": 1, "constraints": 0, "noisy": False}
"""The form of one noise-free objective without constraints."""

SERVES = ("integer", "categorical", "constraints", "objectives", "noise")
"""The keys of an optimiser's ``serves``."""


def categorical(labels):
    """The domain of a categorical variable of ``labels`` (at least 2 strings)."""
    return {"categorical": list(labels)}


def labels(domain):
    """The labels of a categorical domain, or None for another domain."""
    return domain["categorical"] if isinstance(domain, dict) else None


def check_domains(domains, dim, lower, upper, what):
    """``domains`` as a list of ``dim`` checked domains (all continuous when None)."""
    if domains is None:
        return [CONTINUOUS] * dim
    if not isinstance(domains, list) or len(domains) != dim:
        raise PluginError("%s: domains %r is not a list of %d domains" % (what, domains, dim))
    for j, d in enumerate(domains):
        lo, hi = lower[j], upper[j]
        if d == CONTINUOUS:
            continue
        if d == INTEGER:
            if lo != math.floor(lo) or hi != math.floor(hi):
                raise PluginError(
                    "%s: variable %d is integer but its bounds [%r, %r] are not integral"
                    % (what, j, lo, hi)
                )
            continue
        names = labels(d) if isinstance(d, dict) and set(d) == {"categorical"} else None
        if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
            raise PluginError(
                "%s: domain %d is %r; allowed: \"continuous\", \"integer\", "
                "{\"categorical\": [labels]}" % (what, j, d)
            )
        if len(names) < 2 or lo != 0 or hi != len(names) - 1:
            raise PluginError(
                "%s: variable %d is categorical of %d labels; it needs at least 2 and the "
                "bounds [0, %d], not [%r, %r]" % (what, j, len(names), max(len(names), 2) - 1, lo, hi)
            )
    return list(domains)


def check_form(form, what):
    """``form`` as a checked dict of the three keys (``SINGLE`` when None)."""
    if form is None:
        return dict(SINGLE)
    if not isinstance(form, dict) or not set(form) <= set(SINGLE):
        raise PluginError("%s: form %r is not an object of %s" % (what, form, ", ".join(SINGLE)))
    out = dict(SINGLE, **form)
    m, k = out["objectives"], out["constraints"]
    if not (isinstance(m, int) and not isinstance(m, bool) and m >= 1):
        raise PluginError("%s: form.objectives %r is not an integer >= 1" % (what, m))
    if not (isinstance(k, int) and not isinstance(k, bool) and k >= 0):
        raise PluginError("%s: form.constraints %r is not an integer >= 0" % (what, k))
    if not isinstance(out["noisy"], bool):
        raise PluginError("%s: form.noisy %r is not true or false" % (what, out["noisy"]))
    return out


def check_serves(serves):
    """An optimiser's ``serves`` as the entries of ``hello.capabilities`` (only those
    beyond the default)."""
    if not isinstance(serves, dict) or not set(serves) <= set(SERVES):
        raise PluginError("serves %r is not a dict of %s" % (serves, ", ".join(SERVES)))
    out = {}
    for key in ("integer", "categorical", "constraints", "noise"):
        value = serves.get(key, False)
        if not isinstance(value, bool):
            raise PluginError("serves[%r] is %r, not True or False" % (key, value))
        if value:
            out[key] = True
    m = serves.get("objectives", 1)
    if not (isinstance(m, int) and not isinstance(m, bool) and m >= 1):
        raise PluginError("serves['objectives'] is %r, not an integer >= 1" % (m,))
    if m > 1:
        out["objectives"] = m
    return out


def inadmissible(point, domains):
    """The first coordinate of ``point`` that its (integer or categorical) domain does
    not admit (a non-integral value), or None."""
    for j, (v, d) in enumerate(zip(point, domains)):
        if d != CONTINUOUS and v != math.floor(v):
            return j
    return None
