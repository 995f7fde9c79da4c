# placeholder until fetch_models.sh writes the real hashes
files:
  - {name: libonnxruntime.so.1.31.1, sha256: "0"}
  - {name: yolov3-tiny.onnx, sha256: "0"}
  - {name: movenet-lightning.onnx, sha256: "0"}
  - {name: coco.names, sha256: "0"}
