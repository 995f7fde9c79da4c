"""Reading a TF.js graph node's attributes (tfjs_to_onnx.py, tfjs_fold.py)."""
import base64

import numpy as np

TF_DTYPES = {"DT_FLOAT": np.float32, "DT_INT32": np.int32, "DT_BOOL": np.bool_}


def attr_s(node, key, default=None):
    a = node.get("attr", {}).get(key)
    return base64.b64decode(a["s"]).decode() if a and "s" in a else default


def attr_list(node, key, kind, default=None):
    a = node.get("attr", {}).get(key)
    if not a or "list" not in a:
        return default
    vals = a["list"].get(kind, [])
    return [base64.b64decode(v).decode() for v in vals] if kind == "s" else [int(v) for v in vals]


def attr_i(node, key, default=None):
    a = node.get("attr", {}).get(key)
    return int(a["i"]) if a and "i" in a else default


def attr_b(node, key, default=False):
    a = node.get("attr", {}).get(key)
    return bool(a.get("b", False)) if a else default


def attr_type(node, key):
    a = node.get("attr", {}).get(key)
    t = a.get("type") if a else None
    if t not in TF_DTYPES:
        raise ValueError(f"{node['name']}: {key} type {t} not supported")
    return np.dtype(TF_DTYPES[t])
