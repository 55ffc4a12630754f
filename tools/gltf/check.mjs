// Validates a .gltf or .glb with Khronos's glTF validator and prints its animation's samples.
//
//   node tools/gltf/check.mjs FILE
//
// Prints one JSON line: {"errors": N, "warnings": N, "messages": [...first errors...]}, then, when
// there are no errors, one CSV line a keyframe: t,px,py,pz,w,x,y,z, read from the file by the
// spec (accessors, buffer views, the buffer) independently of the writer. Exit status 0 when the
// validator finds no errors, 1 when it finds some, 2 on a usage or reading error.
import { readFileSync } from "node:fs";
import validator from "gltf-validator";

const path = process.argv[2];
if (!path) {
  console.error("usage: node check.mjs FILE.gltf|FILE.glb");
  process.exit(2);
}
const bytes = new Uint8Array(readFileSync(path));
const report = await validator.validateBytes(bytes, { uri: path, maxIssues: 50 });
const errors = report.issues.numErrors, warnings = report.issues.numWarnings;
const messages = report.issues.messages.filter((m) => m.severity === 0).slice(0, 10).map((m) => `${m.code} ${m.pointer ?? ""}: ${m.message}`);
console.log(JSON.stringify({ errors, warnings, messages }));
if (errors > 0) process.exit(1);

// The document and its binary data, from either container.
let json, bin;
const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
if (bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46) {  // "glTF"
  const jsonLength = view.getUint32(12, true);
  json = JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength)));
  const binStart = 20 + jsonLength;
  bin = bytes.subarray(binStart + 8, binStart + 8 + view.getUint32(binStart, true));
} else {
  json = JSON.parse(new TextDecoder().decode(bytes));
  const uri = json.buffers[0].uri;
  bin = new Uint8Array(Buffer.from(uri.substring(uri.indexOf(",") + 1), "base64"));
}
const components = { SCALAR: 1, VEC3: 3, VEC4: 4 };
function read(accessorIndex) {
  const a = json.accessors[accessorIndex];
  const v = json.bufferViews[a.bufferView];
  const n = components[a.type];
  const f = new Float32Array(bin.buffer, bin.byteOffset + (v.byteOffset ?? 0) + (a.byteOffset ?? 0), a.count * n);
  const out = [];
  for (let i = 0; i < a.count; ++i) out.push(Array.from(f.subarray(i * n, i * n + n)));
  return out;
}
const anim = json.animations[0];
const samplerOf = (path) => anim.samplers[anim.channels.find((c) => c.target.path === path).sampler];
const t = read(samplerOf("translation").input), p = read(samplerOf("translation").output), q = read(samplerOf("rotation").output);
for (let i = 0; i < t.length; ++i) {
  const [x, y, z, w] = q[i];
  console.log([t[i][0], ...p[i], w, x, y, z].join(","));
}
