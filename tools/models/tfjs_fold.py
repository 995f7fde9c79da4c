"""Constant folding for tfjs_to_onnx.py: a TF op whose inputs are all known at conversion time
is computed here with numpy instead of becoming ONNX nodes. With a fixed input size, the shape
arithmetic of a graph (Shape, StridedSlice, Range, Pack of sizes ...) folds away entirely.

`fold(op, node, values, shapes)` returns the op's outputs (a list of arrays) or None when the op
is not one folded here; `values` are the inputs' arrays (None where only the shape is known),
`shapes` their static shapes.
"""
import numpy as np

from tfjs_attrs import attr_i, attr_b, attr_list, attr_type


def strided_slice_key(node, begin, end, strides, rank):
    """The numpy index that TF's StridedSlice with this node's masks takes."""
    bm, em = attr_i(node, "begin_mask", 0), attr_i(node, "end_mask", 0)
    elm, nam = attr_i(node, "ellipsis_mask", 0), attr_i(node, "new_axis_mask", 0)
    sam = attr_i(node, "shrink_axis_mask", 0)
    key = []
    for i, (b, e, s) in enumerate(zip(begin, end, strides)):
        bit = 1 << i
        if elm & bit:
            key.append(Ellipsis)
        elif nam & bit:
            key.append(None)
        elif sam & bit:
            key.append(int(b))
        else:
            key.append(slice(None if bm & bit else int(b), None if em & bit else int(e), int(s)))
    return tuple(key)


def _reduce(fn, node, x, axes):
    axes = tuple(int(a) for a in np.array(axes).reshape(-1))
    return fn(x, axis=axes, keepdims=attr_b(node, "keep_dims"))


BINARY = {
    "AddV2": np.add, "Add": np.add, "Sub": np.subtract, "Mul": np.multiply,
    "RealDiv": lambda a, b: (a / b).astype(a.dtype), "FloorDiv": np.floor_divide, "FloorMod": np.mod,
    "Maximum": np.maximum, "Minimum": np.minimum, "Equal": np.equal, "Less": np.less,
    "Greater": np.greater, "GreaterEqual": np.greater_equal, "LogicalAnd": np.logical_and,
    "SquaredDifference": lambda a, b: (a - b) * (a - b),
}
UNARY = {"Abs": np.abs, "Exp": np.exp, "Reciprocal": lambda a: (1 / a).astype(a.dtype),
         "Identity": lambda a: a, "Sigmoid": lambda a: (1 / (1 + np.exp(-a))).astype(a.dtype)}


def fold(op, node, values, shapes):
    if op == "Shape":
        return [np.array(shapes[0], dtype=attr_type(node, "out_type") if "out_type" in node.get("attr", {}) else np.int32)]
    if op == "Size":
        return [np.array(int(np.prod(shapes[0])), dtype=np.int32)]
    if any(v is None for v in values):
        return None
    v = values
    if op in BINARY:
        return [np.asarray(BINARY[op](v[0], v[1]))]
    if op in UNARY:
        return [np.asarray(UNARY[op](v[0]))]
    if op == "AddN":
        out = v[0]
        for x in v[1:]:
            out = out + x
        return [out]
    if op == "Cast":
        return [v[0].astype(attr_type(node, "DstT"))]
    if op == "StridedSlice":
        key = strided_slice_key(node, v[1], v[2], v[3], v[0].ndim)
        return [np.array(v[0][key])]
    if op == "Pack":
        return [np.stack(v, axis=attr_i(node, "axis", 0))]
    if op == "Unpack":
        axis = attr_i(node, "axis", 0)
        return [np.take(v[0], i, axis=axis) for i in range(v[0].shape[axis])]
    if op == "ConcatV2":
        return [np.concatenate(v[:-1], axis=int(v[-1]))]
    if op == "Range":
        start, limit, delta = (x.reshape(-1)[0] for x in v)
        return [np.arange(start, limit, delta).astype(v[0].dtype)]
    if op == "Fill":
        return [np.full([int(d) for d in v[0].reshape(-1)], v[1])]
    if op == "Reshape":
        return [v[0].reshape([int(d) for d in v[1].reshape(-1)])]
    if op == "ExpandDims":
        return [np.expand_dims(v[0], int(v[1].reshape(-1)[0]))]
    if op == "Squeeze":
        dims = attr_list(node, "squeeze_dims", "i", []) or None
        return [np.squeeze(v[0], axis=tuple(dims) if dims else None)]
    if op == "Tile":
        return [np.tile(v[0], [int(m) for m in v[1].reshape(-1)])]
    if op == "Select":
        return [np.where(v[0], v[1], v[2])]
    if op == "Sum":
        return [_reduce(np.sum, node, v[0], v[1]).astype(v[0].dtype)]
    if op == "Max":
        return [_reduce(np.max, node, v[0], v[1])]
    return None
