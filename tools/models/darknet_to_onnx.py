#!/usr/bin/env python3
"""Convert a Darknet YOLOv3-tiny (cfg + weights) into an ONNX graph with the YOLO heads decoded.

Usage: darknet_to_onnx.py CFG WEIGHTS OUT.onnx [--yolo-mask K=A,B,C ...]

  --yolo-mask K=A,B,C  the K-th [yolo] section (from 0) uses anchors A,B,C instead of its
                       cfg's mask: the cfg a set of weights ships with may not be the one they
                       were trained with (see fetch_models.rs for yolov3-tiny's case)

Graph contract (what the Rust side relies on):
  input  `images`      float32 [1, 3, H, W]   RGB, values 0..1, H x W from the cfg's [net]
                                              (416 x 416 for yolov3-tiny); the caller letterboxes.
  output `detections`  float32 [1, N, 5 + C]  one row per anchor box, C = classes (80 for COCO):
                                              (cx, cy, w, h) in input pixels, objectness after
                                              sigmoid, C class probabilities after sigmoid.
  Rows come head by head in cfg order (yolov3-tiny: 13x13 with mask 3,4,5 first, then 26x26
  with its mask; N = 3*13*13 + 3*26*26 = 2535), within a head anchor-major, then grid row,
  then grid column. No threshold and no NMS in the graph.

Supported layers: [convolutional] (batch-norm folded into the weights and bias; leaky or
linear activation), [maxpool], [route], [upsample], [shortcut], [yolo].

The output is deterministic: the same cfg and weights give the same bytes every run (fixed
node and initializer order, raw little-endian float32 tensors, fixed IR and opset versions).
Needs numpy and the `onnx` package (helper API only).
"""
import os
import sys

import numpy as np
import onnx
from onnx import TensorProto, helper

OPSET = 13
IR_VERSION = 7  # the IR version that opset 13 came with; ONNX Runtime 1.31 loads it


def parse_cfg(path):
    """Return the cfg as a list of (section, {key: value-string}) in file order."""
    sections = []
    with open(path, encoding="utf-8") as f:
        for raw in f:
            line = raw.split("#", 1)[0].strip()
            if not line:
                continue
            if line.startswith("["):
                if not line.endswith("]"):
                    raise ValueError(f"{path}: bad section line {raw!r}")
                sections.append((line[1:-1].strip(), {}))
            else:
                if not sections or "=" not in line:
                    raise ValueError(f"{path}: bad line {raw!r}")
                key, value = line.split("=", 1)
                sections[-1][1][key.strip()] = value.strip()
    if not sections or sections[0][0] not in ("net", "network"):
        raise ValueError(f"{path}: first section must be [net]")
    return sections


def ints(text):
    return [int(v) for v in text.replace(" ", "").split(",") if v != ""]


def floats(text):
    return [float(v) for v in text.replace(" ", "").split(",") if v != ""]


class WeightReader:
    """Darknet .weights: int32 major, minor, revision; images seen (int64 from version 0.2 on,
    int32 before); then float32 parameters layer by layer."""

    def __init__(self, path):
        data = open(path, "rb").read()
        major, minor, _revision = np.frombuffer(data, dtype="<i4", count=3)
        offset = 12
        offset += 8 if (major * 10 + minor) >= 2 and major < 1000 and minor < 1000 else 4
        self.values = np.frombuffer(data, dtype="<f4", offset=offset)
        self.pos = 0
        self.path = path

    def take(self, n):
        if self.pos + n > self.values.size:
            raise ValueError(f"{self.path}: weights file too short for the cfg")
        out = self.values[self.pos:self.pos + n]
        self.pos += n
        return out

    def finish(self):
        if self.pos != self.values.size:
            raise ValueError(
                f"{self.path}: {self.values.size - self.pos} float(s) left over: cfg and weights differ")


class Graph:
    def __init__(self):
        self.nodes = []
        self.inits = []
        self.counter = 0

    def name(self, hint):
        self.counter += 1
        return f"{hint}_{self.counter}"

    def const(self, hint, array):
        array = np.ascontiguousarray(array)
        name = self.name(hint)
        dtype = {np.dtype("float32"): TensorProto.FLOAT, np.dtype("int64"): TensorProto.INT64}[array.dtype]
        self.inits.append(helper.make_tensor(name, dtype, list(array.shape),
                                             array.astype(array.dtype.newbyteorder("<")).tobytes(), raw=True))
        return name

    def op(self, op_type, inputs, hint=None, out=None, **attrs):
        out = out or self.name(hint or op_type.lower())
        self.nodes.append(helper.make_node(op_type, inputs, [out], name=f"n{len(self.nodes)}_{op_type}", **attrs))
        return out


def convert(cfg_path, weights_path, masks=None):
    sections = parse_cfg(cfg_path)
    net = sections[0][1]
    width, height, channels = int(net["width"]), int(net["height"]), int(net.get("channels", 3))
    reader = WeightReader(weights_path)
    g = Graph()

    # Per layer: (tensor name, channels, height, width)
    layers = []
    cur = ("images", channels, height, width)
    heads = []
    for index, (kind, opts) in enumerate(sections[1:]):
        x, c, h, w = cur
        if kind == "convolutional":
            filters = int(opts["filters"])
            size = int(opts.get("size", 1))
            stride = int(opts.get("stride", 1))
            pad = size // 2 if int(opts.get("pad", 0)) else int(opts.get("padding", 0))
            groups = int(opts.get("groups", 1))
            bn = int(opts.get("batch_normalize", 0))
            activation = opts.get("activation", "logistic")
            bias = reader.take(filters).astype(np.float64)
            if bn:
                scale = reader.take(filters).astype(np.float64)
                mean = reader.take(filters).astype(np.float64)
                var = reader.take(filters).astype(np.float64)
            weight = reader.take(filters * (c // groups) * size * size).astype(np.float64)
            weight = weight.reshape(filters, c // groups, size, size)
            if bn:
                # Darknet normalises with (x - mean) / (sqrt(var) + 1e-6), then scale, then bias.
                k = scale / (np.sqrt(var) + 0.000001)
                weight = weight * k[:, None, None, None]
                bias = bias - mean * k
            wname = g.const(f"l{index}_w", weight.astype(np.float32))
            bname = g.const(f"l{index}_b", bias.astype(np.float32))
            y = g.op("Conv", [x, wname, bname], f"l{index}_conv", kernel_shape=[size, size],
                     strides=[stride, stride], pads=[pad, pad, pad, pad], group=groups)
            if activation == "leaky":
                y = g.op("LeakyRelu", [y], f"l{index}_leaky", alpha=0.1)
            elif activation == "relu":
                y = g.op("Relu", [y], f"l{index}_relu")
            elif activation == "logistic":
                y = g.op("Sigmoid", [y], f"l{index}_logistic")
            elif activation != "linear":
                raise ValueError(f"layer {index}: activation {activation!r} not supported")
            h = (h + 2 * pad - size) // stride + 1
            w = (w + 2 * pad - size) // stride + 1
            cur = (y, filters, h, w)
        elif kind == "maxpool":
            size = int(opts.get("size", opts.get("stride", 1)))
            stride = int(opts.get("stride", 1))
            padding = int(opts.get("padding", size - 1))
            # Darknet pads `padding` cells split as padding//2 before and the rest after (so
            # yolov3-tiny's size=2 stride=1 pool pads one cell at the right and bottom only and
            # keeps 13x13); padded cells never win the max.
            begin, end = padding // 2, padding - padding // 2
            y = g.op("MaxPool", [x], f"l{index}_maxpool", kernel_shape=[size, size],
                     strides=[stride, stride], pads=[begin, begin, end, end])
            h = (h + padding - size) // stride + 1
            w = (w + padding - size) // stride + 1
            cur = (y, c, h, w)
        elif kind == "upsample":
            stride = int(opts.get("stride", 2))
            scales = g.const(f"l{index}_scales", np.array([1, 1, stride, stride], dtype=np.float32))
            y = g.op("Resize", [x, "", scales], f"l{index}_upsample", mode="nearest",
                     coordinate_transformation_mode="asymmetric", nearest_mode="floor")
            cur = (y, c, h * stride, w * stride)
        elif kind == "route":
            refs = [r if r >= 0 else index + r for r in ints(opts["layers"])]
            parts = [layers[r] for r in refs]
            if len({(p[2], p[3]) for p in parts}) != 1:
                raise ValueError(f"layer {index}: route inputs differ in size")
            if len(parts) == 1:
                cur = parts[0]
            else:
                y = g.op("Concat", [p[0] for p in parts], f"l{index}_route", axis=1)
                cur = (y, sum(p[1] for p in parts), parts[0][2], parts[0][3])
        elif kind == "shortcut":
            ref = int(opts["from"])
            other = layers[ref if ref >= 0 else index + ref]
            if opts.get("activation", "linear") != "linear":
                raise ValueError(f"layer {index}: shortcut activation not supported")
            y = g.op("Add", [x, other[0]], f"l{index}_shortcut")
            cur = (y, c, h, w)
        elif kind == "yolo":
            mask = (masks or {}).get(len(heads), ints(opts["mask"]))
            anchors = np.array(ints(opts["anchors"]), dtype=np.float64).reshape(-1, 2)[mask]
            classes = int(opts["classes"])
            if float(opts.get("scale_x_y", "1")) != 1.0:
                raise ValueError(f"layer {index}: scale_x_y not supported")
            heads.append(decode_head(g, index, x, c, h, w, anchors, classes, width, height))
            cur = (x, c, h, w)
        else:
            raise ValueError(f"layer {index}: [{kind}] not supported")
        layers.append(cur)
    reader.finish()
    if not heads:
        raise ValueError("cfg has no [yolo] layer")

    rows = sum(n for _, n, _ in heads)
    attrs = heads[0][2]
    if len(heads) == 1:
        g.op("Identity", [heads[0][0]], out="detections")
    else:
        g.op("Concat", [t for t, _, _ in heads], out="detections", axis=1)

    graph = helper.make_graph(
        g.nodes, "yolov3_tiny_decoded",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, channels, height, width])],
        [helper.make_tensor_value_info("detections", TensorProto.FLOAT, [1, rows, attrs])],
        initializer=g.inits)
    model = helper.make_model(graph, producer_name="considerate-darknet_to_onnx", producer_version="1",
                              opset_imports=[helper.make_opsetid("", OPSET)])
    model.ir_version = IR_VERSION
    model.doc_string = ("YOLO (Darknet) with decoded heads. detections[0, i] = cx, cy, w, h (input pixels), "
                        "objectness, class probabilities (sigmoid).")
    onnx.checker.check_model(model)
    return model


def decode_head(g, index, x, c, h, w, anchors, classes, net_w, net_h):
    """[1, A*(5+C), h, w] raw conv output -> [1, A*h*w, 5+C] decoded rows."""
    na = len(anchors)
    attrs = 5 + classes
    if c != na * attrs:
        raise ValueError(f"yolo layer {index}: {c} channels, expected {na}*{attrs}")
    p = f"l{index}_yolo"
    shape5 = g.const(f"{p}_shape5", np.array([1, na, attrs, h, w], dtype=np.int64))
    t = g.op("Reshape", [x, shape5], f"{p}_reshape")
    t = g.op("Transpose", [t], f"{p}_nhwc", perm=[0, 1, 3, 4, 2])  # [1, A, h, w, 5+C]

    def sl(start, stop, hint):
        return g.op("Slice", [t, g.const(f"{p}_{hint}_s", np.array([start], dtype=np.int64)),
                              g.const(f"{p}_{hint}_e", np.array([stop], dtype=np.int64)),
                              g.const(f"{p}_{hint}_a", np.array([4], dtype=np.int64))], f"{p}_{hint}")

    txy, twh, rest = sl(0, 2, "txy"), sl(2, 4, "twh"), sl(4, attrs, "rest")
    gx, gy = np.meshgrid(np.arange(w, dtype=np.float64), np.arange(h, dtype=np.float64))
    grid = np.stack([gx, gy], axis=-1).reshape(1, 1, h, w, 2)
    stride = np.array([net_w / w, net_h / h], dtype=np.float64).reshape(1, 1, 1, 1, 2)
    xy = g.op("Add", [g.op("Sigmoid", [txy], f"{p}_sxy"), g.const(f"{p}_grid", grid.astype(np.float32))],
              f"{p}_cell")
    xy = g.op("Mul", [xy, g.const(f"{p}_stride", stride.astype(np.float32))], f"{p}_xy")
    anchor = anchors.reshape(1, na, 1, 1, 2).astype(np.float32)
    wh = g.op("Mul", [g.op("Exp", [twh], f"{p}_ewh"), g.const(f"{p}_anchors", anchor)], f"{p}_wh")
    probs = g.op("Sigmoid", [rest], f"{p}_probs")
    t = g.op("Concat", [xy, wh, probs], f"{p}_decoded", axis=4)
    rows = na * h * w
    t = g.op("Reshape", [t, g.const(f"{p}_shape3", np.array([1, rows, attrs], dtype=np.int64))], f"{p}_rows")
    return t, rows, attrs


def parse_masks(args):
    """{head index: [anchor indices]} from --yolo-mask K=A,B,C arguments."""
    masks = {}
    while args:
        if args[0] != "--yolo-mask" or len(args) < 2 or "=" not in args[1]:
            raise ValueError(f"unexpected argument {args[0]!r}")
        k, mask = args[1].split("=", 1)
        masks[int(k)] = ints(mask)
        args = args[2:]
    return masks


def main(argv):
    try:
        masks = parse_masks(argv[4:])
    except ValueError as e:
        sys.stderr.write(f"darknet_to_onnx: {e}\n")
        masks = None
    if len(argv) < 4 or masks is None:
        sys.stderr.write(__doc__.split("\n\n")[1] + "\n")
        return 2
    model = convert(argv[1], argv[2], masks)
    data = model.SerializeToString(deterministic=True)
    tmp = argv[3] + ".tmp"
    with open(tmp, "wb") as f:
        f.write(data)
    os.replace(tmp, argv[3])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
