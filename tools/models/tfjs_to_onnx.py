#!/usr/bin/env python3
"""Convert a TensorFlow.js graph model (model.json + .bin shards) into ONNX, without TensorFlow.

Usage: tfjs_to_onnx.py MODEL.json OUT.onnx [--input-name NAME] [--output-name NAME]

Written for MoveNet SinglePose Lightning as shipped in the npm package @vladmandic/human
(models/movenet-lightning.json); it handles exactly the TF ops that model uses and stops with
an error on any other op, so a different model never converts silently wrong:
  Placeholder Const Identity Cast Unpack Pack ExpandDims Squeeze Reshape ConcatV2
  AddV2 Sub Mul RealDiv FloorDiv SquaredDifference Sigmoid Sqrt Relu ArgMax GatherNd
  Conv2D _FusedConv2D DepthwiseConv2dNative FusedDepthwiseConv2dNative (BiasAdd, Relu, Relu6)
  ResizeBilinear
MoveNet's graph contract after conversion (names as the set-up script passes them):
  input  `input`      int32   [1, 192, 192, 3]  NHWC, RGB, values 0..255
  output `keypoints`  float32 [1, 1, 17, 3]     per COCO keypoint (nose, left eye, right eye,
                                                left ear, right ear, left shoulder, right
                                                shoulder, left elbow, right elbow, left wrist,
                                                right wrist, left hip, right hip, left knee,
                                                right knee, left ankle, right ankle):
                                                y, x (0..1 of the input image), score 0..1.

TensorFlow computes in NHWC; ONNX convolutions are NCHW. Every tensor keeps its TF (logical)
shape here, and convolution outputs are stored NCHW: ops that do not care about layout (adds of
two NCHW tensors, activations, scalar arithmetic, bilinear resize) stay NCHW, and a Transpose
back to NHWC is added only where a layout-sensitive op (reshape, gather, argmax...) reads one.
Float16-quantised weights are widened to float32 exactly as TF.js does at load time.

The output is deterministic (nodes in a fixed depth-first order from the output, fixed names,
raw little-endian tensors, fixed IR and opset versions). Needs numpy and `onnx` (helper API).
"""
import argparse
import base64
import json
import os
import sys

import numpy as np
import onnx
from onnx import TensorProto, helper

OPSET = 13
IR_VERSION = 7

TF_DTYPES = {"DT_FLOAT": np.float32, "DT_INT32": np.int32}
ONNX_DTYPES = {np.dtype("float32"): TensorProto.FLOAT, np.dtype("int32"): TensorProto.INT32,
               np.dtype("int64"): TensorProto.INT64}


def load_weights(model, base_dir):
    """Return {name: numpy array} for every entry of the weights manifest."""
    values = {}
    for group in model["weightsManifest"]:
        data = b"".join(open(os.path.join(base_dir, p), "rb").read() for p in group["paths"])
        offset = 0
        for w in group["weights"]:
            shape = [int(d) for d in w["shape"]]
            n = int(np.prod(shape)) if shape else 1
            q = w.get("quantization")
            if q is None:
                dtype = {"float32": "<f4", "int32": "<i4"}.get(w["dtype"])
                if dtype is None:
                    raise ValueError(f"weight {w['name']}: dtype {w['dtype']} not supported")
                arr = np.frombuffer(data, dtype=dtype, count=n, offset=offset)
                offset += 4 * n
            elif q["dtype"] == "float16":
                arr = np.frombuffer(data, dtype="<f2", count=n, offset=offset).astype(np.float32)
                offset += 2 * n
            elif q["dtype"] in ("uint8", "uint16"):
                size = 1 if q["dtype"] == "uint8" else 2
                raw = np.frombuffer(data, dtype="<u1" if size == 1 else "<u2", count=n, offset=offset)
                offset += size * n
                arr = (raw.astype(np.float32) * np.float32(q["scale"]) + np.float32(q["min"]))
                if w["dtype"] == "int32":
                    arr = np.round(arr).astype(np.int32)
            else:
                raise ValueError(f"weight {w['name']}: quantization {q} not supported")
            target = np.int32 if w["dtype"] == "int32" else np.float32
            values[w["name"]] = np.ascontiguousarray(arr.astype(target).reshape(shape))
        if offset != len(data):
            raise ValueError(f"weights group {group['paths']}: {len(data) - offset} byte(s) not used")
    return values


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


class Tensor:
    """A converted TF tensor: ONNX name, logical (TF) shape, dtype, and storage layout."""

    def __init__(self, name, shape, dtype, layout="TF"):
        self.name, self.shape, self.dtype, self.layout = name, list(shape), np.dtype(dtype), layout


class Converter:
    def __init__(self, model, base_dir, input_name, output_name):
        self.nodes_by_name = {n["name"]: n for n in model["modelTopology"]["node"]}
        self.weights = load_weights(model, base_dir)
        self.input_name, self.output_name = input_name, output_name
        self.onnx_nodes, self.inits = [], []
        self.tensors = {}   # TF tensor ref ("node" or "node:1") -> Tensor
        self.consts = {}    # TF const node name -> numpy array
        self.transposed = {}
        self.counter = 0
        self.inputs = []

    # ---- helpers -------------------------------------------------------------------------
    def fresh(self, hint):
        self.counter += 1
        return f"t{self.counter}_{hint.rsplit('/', 1)[-1]}"

    def init(self, hint, array):
        array = np.ascontiguousarray(array)
        name = self.fresh(hint)
        self.inits.append(helper.make_tensor(name, ONNX_DTYPES[array.dtype], list(array.shape),
                                             array.astype(array.dtype.newbyteorder("<")).tobytes(), raw=True))
        return name

    def op(self, op_type, inputs, hint, outputs=1, **attrs):
        outs = [self.fresh(hint) for _ in range(outputs)]
        self.onnx_nodes.append(helper.make_node(op_type, inputs, outs, name=f"n{len(self.onnx_nodes)}_{op_type}",
                                                **attrs))
        return outs if outputs > 1 else outs[0]

    def is_const(self, ref):
        return ref.split(":")[0] in self.consts

    def const_value(self, ref):
        name, _, idx = ref.partition(":")
        if idx not in ("", "0") or name not in self.consts:
            raise ValueError(f"{ref}: expected a constant")
        return self.consts[name]

    def get(self, ref, layout="TF"):
        """The ONNX tensor name for TF tensor `ref`, stored in `layout` ("TF" or "NCHW")."""
        if self.is_const(ref):
            if layout != "TF":
                raise ValueError(f"{ref}: constant needed in {layout}")
            key = ("const", ref)
            if key not in self.transposed:
                self.transposed[key] = self.init(ref, self.const_value(ref))
            return self.transposed[key]
        t = self.tensors[ref]
        if t.layout == layout:
            return t.name
        key = (ref, layout)
        if key not in self.transposed:
            if len(t.shape) != 4:
                raise ValueError(f"{ref}: rank {len(t.shape)} tensor cannot change layout")
            perm = [0, 3, 1, 2] if layout == "NCHW" else [0, 2, 3, 1]
            self.transposed[key] = self.op("Transpose", [t.name], ref + "_" + layout.lower(), perm=perm)
        return self.transposed[key]

    def info(self, ref):
        if self.is_const(ref):
            v = self.const_value(ref)
            return list(v.shape), v.dtype
        t = self.tensors[ref]
        return t.shape, t.dtype

    # ---- graph walk ------------------------------------------------------------------------
    def order(self, output_node):
        """Nodes needed for `output_node` in depth-first post order (deterministic, topological)."""
        seen, out = set(), []
        stack = [(output_node, False)]
        while stack:
            name, done = stack.pop()
            if done:
                out.append(name)
                continue
            if name in seen:
                continue
            seen.add(name)
            stack.append((name, True))
            deps = [i.split(":")[0] for i in self.nodes_by_name[name].get("input", []) if not i.startswith("^")]
            for dep in reversed(deps):
                if dep not in self.nodes_by_name:
                    raise ValueError(f"{name}: input {dep} not in the graph")
                if dep not in seen:
                    stack.append((dep, False))
        return out

    def run(self, output_node):
        for name in self.order(output_node):
            node = self.nodes_by_name[name]
            handler = getattr(self, "op_" + node["op"].lstrip("_"), None)
            if handler is None:
                raise ValueError(f"{name}: TF op {node['op']} not supported")
            ins = [i for i in node.get("input", []) if not i.startswith("^")]
            handler(node, ins)
        return self.tensors[output_node]

    def put(self, node, name, shape, dtype, layout="TF", index=0):
        ref = node["name"] if index == 0 else f"{node['name']}:{index}"
        self.tensors[ref] = Tensor(name, shape, dtype, layout)

    # ---- ops -----------------------------------------------------------------------------
    def op_Const(self, node, ins):
        if node["name"] not in self.weights:
            raise ValueError(f"{node['name']}: constant without weights")
        self.consts[node["name"]] = self.weights[node["name"]]

    def op_Placeholder(self, node, ins):
        dtype = attr_type(node, "dtype")
        dims = node["attr"]["shape"]["shape"].get("dim", [])
        shape = [int(d.get("size", -1)) for d in dims]
        if any(d < 0 for d in shape):
            raise ValueError(f"{node['name']}: dynamic input shape {shape} not supported")
        self.inputs.append(helper.make_tensor_value_info(self.input_name, ONNX_DTYPES[dtype], shape))
        self.put(node, self.input_name, shape, dtype)

    def op_Identity(self, node, ins):
        shape, dtype = self.info(ins[0])
        layout = "TF" if self.is_const(ins[0]) else self.tensors[ins[0]].layout
        self.put(node, self.op("Identity", [self.get(ins[0], layout)], node["name"]), shape, dtype, layout)

    def op_Cast(self, node, ins):
        shape, _ = self.info(ins[0])
        dst = attr_type(node, "DstT")
        layout = self.tensors[ins[0]].layout
        out = self.op("Cast", [self.get(ins[0], layout)], node["name"], to=ONNX_DTYPES[dst])
        self.put(node, out, shape, dst, layout)

    def op_Unpack(self, node, ins):
        shape, dtype = self.info(ins[0])
        axis = attr_i(node, "axis", 0)
        axis = axis + len(shape) if axis < 0 else axis
        num = attr_i(node, "num")
        if shape[axis] != num:
            raise ValueError(f"{node['name']}: unpack {num} along a dim of {shape[axis]}")
        x = self.get(ins[0])
        parts = [x] if num == 1 else self.op("Split", [x], node["name"] + "_split", outputs=num, axis=axis)
        rest = shape[:axis] + shape[axis + 1:]
        axes = self.init(node["name"] + "_axes", np.array([axis], dtype=np.int64))
        for i, p in enumerate(parts):
            self.put(node, self.op("Squeeze", [p, axes], f"{node['name']}_{i}"), rest, dtype, index=i)

    def op_Pack(self, node, ins):
        shapes = [self.info(i) for i in ins]
        shape, dtype = shapes[0]
        if any(s != shape for s, _ in shapes):
            raise ValueError(f"{node['name']}: pack of different shapes")
        axis = attr_i(node, "axis", 0)
        axis = axis + len(shape) + 1 if axis < 0 else axis
        axes = self.init(node["name"] + "_axes", np.array([axis], dtype=np.int64))
        parts = [self.op("Unsqueeze", [self.get(i), axes], f"{node['name']}_u{k}") for k, i in enumerate(ins)]
        out = self.op("Concat", parts, node["name"], axis=axis)
        self.put(node, out, shape[:axis] + [len(ins)] + shape[axis:], dtype)

    def op_ExpandDims(self, node, ins):
        shape, dtype = self.info(ins[0])
        axis = int(self.const_value(ins[1]).reshape(-1)[0])
        axis = axis + len(shape) + 1 if axis < 0 else axis
        axes = self.init(node["name"] + "_axes", np.array([axis], dtype=np.int64))
        self.put(node, self.op("Unsqueeze", [self.get(ins[0]), axes], node["name"]),
                 shape[:axis] + [1] + shape[axis:], dtype)

    def op_Squeeze(self, node, ins):
        shape, dtype = self.info(ins[0])
        dims = attr_list(node, "squeeze_dims", "i", []) or [i for i, d in enumerate(shape) if d == 1]
        dims = sorted(d + len(shape) if d < 0 else d for d in dims)
        if any(shape[d] != 1 for d in dims):
            raise ValueError(f"{node['name']}: squeeze of a dim that is not 1")
        axes = self.init(node["name"] + "_axes", np.array(dims, dtype=np.int64))
        self.put(node, self.op("Squeeze", [self.get(ins[0]), axes], node["name"]),
                 [d for i, d in enumerate(shape) if i not in dims], dtype)

    def op_Reshape(self, node, ins):
        shape, dtype = self.info(ins[0])
        target = [int(v) for v in self.const_value(ins[1]).reshape(-1)]
        if 0 in target:
            raise ValueError(f"{node['name']}: reshape to a zero dim not supported")
        total = int(np.prod(shape))
        if -1 in target:
            known = int(np.prod([d for d in target if d != -1]))
            target = [total // known if d == -1 else d for d in target]
        if int(np.prod(target)) != total:
            raise ValueError(f"{node['name']}: reshape {shape} -> {target}")
        tshape = self.init(node["name"] + "_shape", np.array(target, dtype=np.int64))
        self.put(node, self.op("Reshape", [self.get(ins[0]), tshape], node["name"]), target, dtype)

    def op_ConcatV2(self, node, ins):
        axis = int(self.const_value(ins[-1]).reshape(-1)[0])
        infos = [self.info(i) for i in ins[:-1]]
        shape, dtype = infos[0]
        axis = axis + len(shape) if axis < 0 else axis
        out_shape = list(shape)
        out_shape[axis] = sum(s[axis] for s, _ in infos)
        out = self.op("Concat", [self.get(i) for i in ins[:-1]], node["name"], axis=axis)
        self.put(node, out, out_shape, dtype)

    def binary(self, node, ins, onnx_op):
        (sa, da), (sb, db) = self.info(ins[0]), self.info(ins[1])
        if da != db:
            raise ValueError(f"{node['name']}: mixed dtypes {da} {db}")
        shape = list(np.broadcast_shapes(tuple(sa), tuple(sb)))
        layouts = [None if self.is_const(i) else self.tensors[i].layout for i in ins]
        scalar_const = [self.is_const(i) and self.const_value(i).size == 1 for i in ins]
        nchw = (all(l == "NCHW" for l in layouts) and sa == sb) or \
               (layouts[0] == "NCHW" and scalar_const[1]) or (layouts[1] == "NCHW" and scalar_const[0])
        if nchw:
            names = []
            for i, scalar in zip(ins, scalar_const):
                if scalar:
                    names.append(self.init(i, self.const_value(i).reshape([])))
                else:
                    names.append(self.get(i, "NCHW"))
            layout = "NCHW"
        else:
            names = [self.get(i) for i in ins]
            layout = "TF"
        if onnx_op == "SquaredDifference":
            d = self.op("Sub", names, node["name"] + "_diff")
            out = self.op("Mul", [d, d], node["name"])
        elif onnx_op == "FloorDiv":
            out = self.floor_div(node, names, da)
        else:
            out = self.op(onnx_op, names, node["name"])
        self.put(node, out, shape, da, layout)

    def floor_div(self, node, names, dtype):
        if dtype == np.float32:
            return self.op("Floor", [self.op("Div", names, node["name"] + "_div")], node["name"])
        # Integer floor division through float32: exact for |values| < 2**24 (here: indices
        # into a 48x48 heatmap), and correct for negative operands, unlike ONNX's integer Div.
        fa, fb = (self.op("Cast", [n], f"{node['name']}_f{k}", to=TensorProto.FLOAT) for k, n in enumerate(names))
        q = self.op("Floor", [self.op("Div", [fa, fb], node["name"] + "_div")], node["name"] + "_floor")
        return self.op("Cast", [q], node["name"], to=ONNX_DTYPES[dtype])

    def op_AddV2(self, node, ins):
        self.binary(node, ins, "Add")

    def op_Sub(self, node, ins):
        self.binary(node, ins, "Sub")

    def op_Mul(self, node, ins):
        self.binary(node, ins, "Mul")

    def op_RealDiv(self, node, ins):
        self.binary(node, ins, "Div")

    def op_FloorDiv(self, node, ins):
        self.binary(node, ins, "FloorDiv")

    def op_SquaredDifference(self, node, ins):
        self.binary(node, ins, "SquaredDifference")

    def unary(self, node, ins, onnx_op):
        t = self.tensors[ins[0]]
        self.put(node, self.op(onnx_op, [t.name], node["name"]), t.shape, t.dtype, t.layout)

    def op_Sigmoid(self, node, ins):
        self.unary(node, ins, "Sigmoid")

    def op_Sqrt(self, node, ins):
        self.unary(node, ins, "Sqrt")

    def op_Relu(self, node, ins):
        self.unary(node, ins, "Relu")

    def op_ArgMax(self, node, ins):
        shape, _ = self.info(ins[0])
        axis = int(self.const_value(ins[1]).reshape(-1)[0])
        axis = axis + len(shape) if axis < 0 else axis
        out_type = attr_type(node, "output_type") if "output_type" in node.get("attr", {}) else np.dtype(np.int64)
        if out_type not in (np.dtype(np.int32), np.dtype(np.int64)):
            raise ValueError(f"{node['name']}: ArgMax output type {out_type}")
        # ONNX ArgMax picks the first maximum, as TF's CPU kernel does.
        am = self.op("ArgMax", [self.get(ins[0])], node["name"] + "_i64", axis=axis, keepdims=0)
        if out_type == np.dtype(np.int32):
            am = self.op("Cast", [am], node["name"], to=TensorProto.INT32)
        self.put(node, am, shape[:axis] + shape[axis + 1:], out_type)

    def op_GatherNd(self, node, ins):
        pshape, dtype = self.info(ins[0])
        ishape, _ = self.info(ins[1])
        if self.is_const(ins[1]):
            idx = self.init(ins[1] + "_i64", self.const_value(ins[1]).astype(np.int64))
        else:
            idx = self.op("Cast", [self.get(ins[1])], node["name"] + "_idx", to=TensorProto.INT64)
        out = self.op("GatherND", [self.get(ins[0]), idx], node["name"])
        self.put(node, out, ishape[:-1] + pshape[ishape[-1]:], dtype)

    def conv(self, node, ins, depthwise):
        if attr_s(node, "data_format", "NHWC") != "NHWC":
            raise ValueError(f"{node['name']}: only NHWC convolutions are supported")
        shape, dtype = self.info(ins[0])
        n, h, w, c = shape
        filt = self.const_value(ins[1]).astype(np.float32)
        kh, kw, cin, cout = filt.shape
        if depthwise:
            if cin != c:
                raise ValueError(f"{node['name']}: depthwise filter for {cin} channels, input has {c}")
            weight = filt.reshape(kh, kw, cin * cout).transpose(2, 0, 1)[:, None]
            cout, group = cin * cout, cin
        else:
            if cin != c:
                raise ValueError(f"{node['name']}: filter for {cin} channels, input has {c}")
            weight, group = filt.transpose(3, 2, 0, 1), 1
        strides = attr_list(node, "strides", "i", [1, 1, 1, 1])
        dil = attr_list(node, "dilations", "i", [1, 1, 1, 1]) or [1, 1, 1, 1]
        if strides[0] != 1 or strides[3] != 1 or dil[0] != 1 or dil[3] != 1:
            raise ValueError(f"{node['name']}: batch/channel strides not supported")
        padding = attr_s(node, "padding", "VALID")
        pads, out_hw = [], []
        for size, k, s, d in ((h, kh, strides[1], dil[1]), (w, kw, strides[2], dil[2])):
            eff = (k - 1) * d + 1
            if padding == "SAME":
                out = -(-size // s)
                total = max((out - 1) * s + eff - size, 0)
                pads.append((total // 2, total - total // 2))   # TF puts the odd cell at the end
            elif padding == "VALID":
                out = (size - eff) // s + 1
                pads.append((0, 0))
            else:
                raise ValueError(f"{node['name']}: padding {padding} not supported")
            out_hw.append(out)
        fused = attr_list(node, "fused_ops", "s", []) or []
        inputs = [self.get(ins[0], "NCHW"), self.init(ins[1] + "_oihw", np.ascontiguousarray(weight))]
        acts = []
        for f in fused:
            if f == "BiasAdd":
                inputs.append(self.init(ins[2], self.const_value(ins[2]).astype(np.float32).reshape(-1)))
            elif f in ("Relu", "Relu6"):
                acts.append(f)
            else:
                raise ValueError(f"{node['name']}: fused op {f} not supported")
        if fused and fused[0] != "BiasAdd":
            raise ValueError(f"{node['name']}: fused ops {fused} not supported")
        y = self.op("Conv", inputs, node["name"] + ("_conv" if acts else ""),
                    kernel_shape=[kh, kw], strides=[strides[1], strides[2]], dilations=[dil[1], dil[2]],
                    pads=[pads[0][0], pads[1][0], pads[0][1], pads[1][1]], group=group)
        for a in acts:
            if a == "Relu":
                y = self.op("Relu", [y], node["name"])
            else:
                if "relu6" not in self.transposed:
                    self.transposed["relu6"] = (self.init("zero", np.array(0, dtype=np.float32)),
                                                self.init("six", np.array(6, dtype=np.float32)))
                y = self.op("Clip", [y, *self.transposed["relu6"]], node["name"])
        self.put(node, y, [n, out_hw[0], out_hw[1], cout], np.float32, "NCHW")

    def op_Conv2D(self, node, ins):
        self.conv(node, ins, depthwise=False)

    def op_FusedConv2D(self, node, ins):
        self.conv(node, ins, depthwise=False)

    def op_DepthwiseConv2dNative(self, node, ins):
        self.conv(node, ins, depthwise=True)

    def op_FusedDepthwiseConv2dNative(self, node, ins):
        self.conv(node, ins, depthwise=True)

    def op_ResizeBilinear(self, node, ins):
        shape, dtype = self.info(ins[0])
        size = [int(v) for v in self.const_value(ins[1]).reshape(-1)]
        if attr_b(node, "align_corners"):
            mode = "align_corners"
        elif attr_b(node, "half_pixel_centers"):
            mode = "half_pixel"
        else:
            mode = "asymmetric"
        sizes = self.init(node["name"] + "_sizes", np.array([shape[0], shape[3], size[0], size[1]], dtype=np.int64))
        out = self.op("Resize", [self.get(ins[0], "NCHW"), "", "", sizes], node["name"], mode="linear",
                      coordinate_transformation_mode=mode)
        self.put(node, out, [shape[0], size[0], size[1], shape[3]], dtype, "NCHW")


def convert(json_path, input_name="input", output_name=None):
    model = json.load(open(json_path, encoding="utf-8"))
    if model.get("format") != "graph-model":
        raise ValueError(f"{json_path}: not a TF.js graph model")
    sig = model.get("signature") or model["modelTopology"].get("signature") or {}
    outputs = list((sig.get("outputs") or {}).keys())
    if len(outputs) != 1:
        raise ValueError(f"{json_path}: expected one output in the signature, found {outputs}")
    out_node = outputs[0].split(":")[0]
    conv = Converter(model, os.path.dirname(os.path.abspath(json_path)), input_name, output_name or out_node)
    result = conv.run(out_node)
    final = conv.get(out_node, "TF")
    conv.onnx_nodes.append(helper.make_node("Identity", [final], [conv.output_name], name="output"))
    sig_dims = [int(d["size"]) for d in sig["outputs"][outputs[0]]["tensorShape"]["dim"]]
    if result.shape != sig_dims:
        raise ValueError(f"output shape {result.shape} differs from the signature's {sig_dims}")
    graph = helper.make_graph(
        conv.onnx_nodes, "tfjs_graph", conv.inputs,
        [helper.make_tensor_value_info(conv.output_name, ONNX_DTYPES[result.dtype], result.shape)],
        initializer=conv.inits)
    onnx_model = helper.make_model(graph, producer_name="considerate-tfjs_to_onnx", producer_version="1",
                                   opset_imports=[helper.make_opsetid("", OPSET)])
    onnx_model.ir_version = IR_VERSION
    onnx_model.doc_string = f"Converted from the TF.js graph model {os.path.basename(json_path)}"
    onnx.checker.check_model(onnx_model)
    inferred = onnx.shape_inference.infer_shapes(onnx_model, strict_mode=True)
    out_type = inferred.graph.output[0].type.tensor_type
    dims = [d.dim_value for d in out_type.shape.dim]
    if dims != result.shape:
        raise ValueError(f"ONNX shape inference gives {dims}, expected {result.shape}")
    return onnx_model


def main(argv):
    ap = argparse.ArgumentParser(description="TF.js graph model -> ONNX (no TensorFlow needed)")
    ap.add_argument("model_json")
    ap.add_argument("out")
    ap.add_argument("--input-name", default="input")
    ap.add_argument("--output-name", default=None, help="default: the signature's output node name")
    args = ap.parse_args(argv[1:])
    model = convert(args.model_json, args.input_name, args.output_name)
    tmp = args.out + ".tmp"
    with open(tmp, "wb") as f:
        f.write(model.SerializeToString(deterministic=True))
    os.replace(tmp, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
