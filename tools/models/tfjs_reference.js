// A reference run of a TF.js graph model with TF.js itself (CPU backend), to validate a
// conversion by tfjs_to_onnx.py: node tfjs_reference.js MODEL.json INPUT.bin H W OUT.json
// (INPUT.bin: raw little-endian int32 NHWC RGB; OUT.json: {shape, data} of the first output).
// Needs the npm packages @tensorflow/tfjs-core, -converter and -backend-cpu 4.22.0 (not set up
// by the project: a one-off check).
const tf = require('@tensorflow/tfjs-core');
require('@tensorflow/tfjs-backend-cpu');
const tfc = require('@tensorflow/tfjs-converter');
const fs = require('fs'); const path = require('path');
async function main() {
  const [json, inp, H, W, out] = process.argv.slice(2);
  const model = JSON.parse(fs.readFileSync(json));
  const dir = path.dirname(json);
  const specs = [], bufs = [];
  for (const g of model.weightsManifest) { for (const w of g.weights) specs.push(w); for (const p of g.paths) bufs.push(fs.readFileSync(path.join(dir, p))); }
  const all = Buffer.concat(bufs);
  const handler = { load: async () => ({ modelTopology: model.modelTopology, weightSpecs: specs,
    weightData: all.buffer.slice(all.byteOffset, all.byteOffset + all.byteLength), format: model.format,
    generatedBy: model.generatedBy, convertedBy: model.convertedBy, signature: model.signature, userDefinedMetadata: model.userDefinedMetadata }) };
  await tf.setBackend('cpu');
  const m = await tfc.loadGraphModel(handler);
  const raw = fs.readFileSync(inp);
  const x = tf.tensor(new Int32Array(raw.buffer, raw.byteOffset, raw.byteLength / 4), [1, +H, +W, 3], 'int32');
  const y = m.execute(x);
  fs.writeFileSync(out, JSON.stringify({ shape: y.shape, data: Array.from(await y.data()) }));
}
main().catch(e => { console.error(e); process.exit(1); });
