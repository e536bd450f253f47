"""Python values as the case keys' TOML text, the form ``--set`` takes, so a
dict of keys is validated by the same code and with the same messages as the
command line's overrides."""

import json
import math
from numbers import Integral, Real

from .errors import InputError


def toml_value(key, value):
    """The TOML text of ``value`` for case key ``key`` (InputError otherwise)."""
    if getattr(value, "ndim", None) == 0 and hasattr(value, "item"):
        value = value.item()  # a NumPy scalar as the Python value it holds
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, Integral):
        return str(int(value))
    if isinstance(value, Real):
        x = float(value)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)  # the shortest text that reads back to the same double
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)  # JSON's escapes are TOML's
    if isinstance(value, (list, tuple)) or hasattr(value, "tolist"):
        items = value.tolist() if hasattr(value, "tolist") else value
        return "[" + ", ".join(toml_value(key, v) for v in items) + "]"
    raise InputError(f"{key}: a {type(value).__name__} is not a case value "
                     "(a number, a string, a bool or a list of them)", key)


def assignments(keys):
    """``{"load.v": 300.0}`` or ``{"load": {"v": 300.0}}`` as
    ``["load.v=300.0"]``, in the dict's order."""
    if keys is None:
        return []
    if not hasattr(keys, "items"):
        raise InputError(f"set: a {type(keys).__name__}: give a dict of "
                         "case keys ({'load.v': 300.0})", "set")
    out = []
    for name, value in keys.items():
        if not isinstance(name, str):
            raise InputError(f"{name!r}: a case key is a string 'section.key'", str(name))
        if hasattr(value, "items"):
            for sub, v in value.items():
                out.append(f"{name}.{sub}={toml_value(f'{name}.{sub}', v)}")
        else:
            out.append(f"{name}={toml_value(name, value)}")
    return out
