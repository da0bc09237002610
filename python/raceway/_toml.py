"""TOML text of Python values: dicts as tables, lists of dicts as arrays of tables.

What `Case.from_dict` and `Case.set` hand to the case reader (the C++ reader validates it: this
only writes the text). The standard library reads TOML (tomllib) but does not write it.
"""

import json
import math
import numbers
import re

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def key(name):
    if not isinstance(name, str):
        raise TypeError(f"TOML keys are strings, not {type(name).__name__}: {name!r}")
    return name if _BARE_KEY.match(name) else json.dumps(name)


def value(v):
    """The TOML text of one value (a string, number, bool, list or inline table)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        # A JSON string is a TOML basic string (same escapes; \u for the rest).
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        x = float(v)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{key(k)} = {value(x)}" for k, x in v.items()) + " }"
    if hasattr(v, "tolist") and not isinstance(v, (str, bytes)):  # numpy arrays and scalars
        return value(v.tolist())
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(value(x) for x in v) + "]"
    raise TypeError(f"no TOML value for {type(v).__name__}: {v!r}")


def _is_table_array(v):
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(isinstance(x, dict) for x in v)


def dumps(document):
    """A TOML document of a dict: plain keys first, then [tables] and [[arrays of tables]]."""
    if not isinstance(document, dict):
        raise TypeError(f"a case or sweep is a dict of tables, not {type(document).__name__}")
    lines = []
    _table(document, [], lines)
    return "\n".join(lines) + "\n"


def _table(table, path, lines):
    for k, v in table.items():
        if not isinstance(v, dict) and not _is_table_array(v):
            lines.append(f"{key(k)} = {value(v)}")
    for k, v in table.items():
        sub = path + [key(k)]
        if isinstance(v, dict):
            lines.append("")
            lines.append("[" + ".".join(sub) + "]")
            _table(v, sub, lines)
        elif _is_table_array(v):
            for entry in v:
                lines.append("")
                lines.append("[[" + ".".join(sub) + "]]")
                _table(entry, sub, lines)
