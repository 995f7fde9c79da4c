#!/usr/bin/env python3
"""Sanity check of the converted perception models with the onnxruntime Python package.

Usage: check_models.py MODELS_DIR IMAGE

  * yolov3-tiny.onnx on IMAGE (letterboxed to 416x416 with gray 0.5 padding) must find a
    person with score (objectness * class probability) >= 0.9;
  * movenet-lightning.onnx on a square crop around that person must give plausible keypoints:
    nose above both hips, both shoulders above both hips, mean keypoint score >= 0.3.
Prints the numbers; exits 1 when a check fails.
"""
import sys

import numpy as np
import onnxruntime as ort
from PIL import Image

KEYPOINTS = ["nose", "left_eye", "right_eye", "left_ear", "right_ear", "left_shoulder",
             "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist", "left_hip",
             "right_hip", "left_knee", "right_knee", "left_ankle", "right_ankle"]


def session(path):
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 2
    return ort.InferenceSession(path, opts, providers=["CPUExecutionProvider"])


def letterbox(img, size):
    w, h = img.size
    s = min(size / w, size / h)
    nw, nh = round(w * s), round(h * s)
    canvas = np.full((size, size, 3), 0.5, dtype=np.float32)
    dx, dy = (size - nw) // 2, (size - nh) // 2
    canvas[dy:dy + nh, dx:dx + nw] = np.asarray(img.resize((nw, nh), Image.BILINEAR), dtype=np.float32) / 255.0
    return canvas.transpose(2, 0, 1)[None], s, dx, dy


def iou(a, b):
    ix = max(0.0, min(a[2], b[2]) - max(a[0], b[0]))
    iy = max(0.0, min(a[3], b[3]) - max(a[1], b[1]))
    inter = ix * iy
    return inter / ((a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter + 1e-9)


def detect(models, img, names):
    sess = session(f"{models}/yolov3-tiny.onnx")
    inp = sess.get_inputs()[0]
    out = sess.get_outputs()[0]
    print(f"yolov3-tiny.onnx: input {inp.name} {inp.shape} {inp.type}; output {out.name} {out.shape} {out.type}")
    x, s, dx, dy = letterbox(img, 416)
    det = sess.run(["detections"], {"images": x})[0][0]
    scores = det[:, 4:5] * det[:, 5:]
    cls = scores.argmax(1)
    best = scores.max(1)
    boxes = []
    for i in np.argsort(-best):
        if best[i] < 0.3:
            break
        cx, cy, bw, bh = det[i, :4]
        box = [(cx - bw / 2 - dx) / s, (cy - bh / 2 - dy) / s, (cx + bw / 2 - dx) / s, (cy + bh / 2 - dy) / s]
        if all(iou(box, b) < 0.45 or c != cls[i] for b, c, _ in boxes):
            boxes.append((box, cls[i], float(best[i])))
    for box, c, score in boxes:
        print(f"  {names[c]:<10} {score:.3f}  box x0={box[0]:.0f} y0={box[1]:.0f} x1={box[2]:.0f} y1={box[3]:.0f}")
    people = [b for b in boxes if names[b[1]] == "person"]
    return people[0] if people else None


def pose(models, img, box):
    sess = session(f"{models}/movenet-lightning.onnx")
    inp = sess.get_inputs()[0]
    out = sess.get_outputs()[0]
    print(f"movenet-lightning.onnx: input {inp.name} {inp.shape} {inp.type}; output {out.name} {out.shape} {out.type}")
    x0, y0, x1, y1 = box
    side = 1.25 * max(x1 - x0, y1 - y0)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    crop_box = (round(cx - side / 2), round(cy - side / 2), round(cx + side / 2), round(cy + side / 2))
    crop = img.crop(crop_box).resize((192, 192), Image.BILINEAR)  # outside the image: black
    x = np.asarray(crop, dtype=np.int32)[None]
    kp = sess.run([out.name], {inp.name: x})[0]
    assert kp.shape == (1, 1, 17, 3), kp.shape
    kp = kp[0, 0]
    w = crop_box[2] - crop_box[0]
    h = crop_box[3] - crop_box[1]
    pts = {}
    for name, (ky, kx, score) in zip(KEYPOINTS, kp):
        px, py = crop_box[0] + kx * w, crop_box[1] + ky * h
        pts[name] = (px, py, float(score))
        print(f"  {name:<15} y={ky:.3f} x={kx:.3f} score={score:.3f}  (image x={px:.0f} y={py:.0f})")
    return pts


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    models, image = argv[1], argv[2]
    names = [n.strip() for n in open(f"{models}/coco.names", encoding="utf-8") if n.strip()]
    img = Image.open(image).convert("RGB")
    print(f"image {image}: {img.size[0]}x{img.size[1]}")
    person = detect(models, img, names)
    ok = True
    if person is None or person[2] < 0.9:
        print(f"summary: FAILED: no person >= 0.9 (best {person[2] if person else None})")
        return 1
    print(f"person score {person[2]:.3f} >= 0.9: ok")
    pts = pose(models, img, person[0])
    hips_y = min(pts["left_hip"][1], pts["right_hip"][1])
    mean_score = float(np.mean([p[2] for p in pts.values()]))
    checks = {
        "nose above hips": pts["nose"][1] < hips_y,
        "shoulders above hips": max(pts["left_shoulder"][1], pts["right_shoulder"][1]) < hips_y,
        f"mean keypoint score {mean_score:.3f} >= 0.3": mean_score >= 0.3,
    }
    for what, good in checks.items():
        print(f"{what}: {'ok' if good else 'FAIL'}")
        ok = ok and good
    print(f"summary: person {person[2]:.3f}; nose y={pts['nose'][1]:.0f} hips y={hips_y:.0f} (image px); "
          f"mean keypoint score {mean_score:.3f}; {'ok' if ok else 'FAILED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
