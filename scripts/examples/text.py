"""The bytes of the examples: numbers rounded to six decimals, OBJ and JSON
text, and writing (or, with --check, comparing) only what changed."""
import json
import os


def num(x):
    """Shortest text of x rounded to 6 decimals ("-0" folded into "0")."""
    r = round(float(x), 6)
    if r == 0:
        return "0"
    s = "%.6f" % r
    s = s.rstrip("0").rstrip(".")
    return s


CHECK_ONLY = False   # --check: compare instead of writing
DIFFERENT = []       # files that are not what this script writes


def write_text(path, text):
    """Writes only when the bytes differ, through a temporary file and rename,
    so regenerating leaves unchanged files untouched (and git quiet)."""
    if os.path.exists(path):
        with open(path, "r", encoding="utf-8", newline="") as f:
            if f.read() == text:
                return
    if CHECK_ONLY:
        DIFFERENT.append(path)
        return
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    os.replace(tmp, path)


def obj_text(header, points, faces):
    lines = ["# " + h for h in header]
    lines += ["v %s %s %s" % (num(p[0]), num(p[1]), num(p[2])) for p in points]
    lines += ["f " + " ".join(str(i + 1) for i in f) for f in faces]
    return "\n".join(lines) + "\n"


def json_text(obj):
    """Indented JSON, but short numeric lists (vectors, keys) on one line, so a
    scene stays readable and diffs stay local."""
    def enc(o, indent):
        pad = "  " * indent
        if isinstance(o, dict):
            if not o:
                return "{}"
            items = [pad + "  " + json.dumps(k) + ": " + enc(v, indent + 1) for k, v in o.items()]
            flat = "{" + ", ".join(json.dumps(k) + ": " + enc(v, 0) for k, v in o.items()) + "}"
            if len(flat) <= 100 and all(not isinstance(v, (dict, list)) or _is_flat(v)
                                        for v in o.values()):
                return flat
            return "{\n" + ",\n".join(items) + "\n" + pad + "}"
        if isinstance(o, list):
            if _is_flat(o):
                return "[" + ", ".join(enc(v, 0) for v in o) + "]"
            return "[\n" + ",\n".join(pad + "  " + enc(v, indent + 1) for v in o) + "\n" + pad + "]"
        if isinstance(o, bool) or o is None or isinstance(o, str):
            return json.dumps(o)
        if isinstance(o, int):
            return str(o)
        return num(o)
    return enc(obj, 0) + "\n"


def _is_flat(lst):
    if isinstance(lst, dict):
        return False
    if all(isinstance(v, (int, float, str, bool)) for v in lst):
        return True
    return all(isinstance(v, (int, float, str, bool)) or
               (isinstance(v, list) and all(isinstance(w, (int, float)) for w in v) and len(v) <= 4)
               for v in lst) and len(lst) <= 12
