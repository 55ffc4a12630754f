// Validates a .gltf or .glb with Khronos's glTF validator and prints its animation's samples.
//
//   node tools/gltf/check.mjs FILE
//
// Prints one JSON line: {"errors": N, "warnings": N, "messages": [...first errors...]}, then, when
// there are no errors, the animation read from the file by the spec (accessors, buffer views, the
// buffer) independently of the writer, each channel at its keyframes and halfway between. Exit status 0 when the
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
// Each channel evaluated as the spec says (LINEAR: lerp, or slerp for rotations; STEP; CUBICSPLINE:
// the cubic Hermite on the keyframes' in and out tangents, rotations normalized after), at its
// keyframes and halfway between them: "T,kind,t,px,py,pz" and "R,kind,t,w,x,y,z", kind key or mid.
function channel(path) {
  const s = anim.samplers[anim.channels.find((c) => c.target.path === path).sampler];
  const t = read(s.input).map((v) => v[0]), out = read(s.output);
  const cubic = s.interpolation === "CUBICSPLINE";
  const value = (k) => (cubic ? out[3 * k + 1] : out[k]);
  const inTangent = (k) => out[3 * k], outTangent = (k) => out[3 * k + 2];
  const rotation = path === "rotation";
  const normalize = (v) => { const n = Math.hypot(...v); return v.map((x) => x / n); };
  function at(k, u) {
    const a = value(k), b = value(k + 1);
    if (s.interpolation === "STEP") return a;
    if (cubic) {
      const td = t[k + 1] - t[k], u2 = u * u, u3 = u2 * u;
      const r = a.map((_, c) => (2 * u3 - 3 * u2 + 1) * a[c] + td * (u3 - 2 * u2 + u) * outTangent(k)[c] +
                               (-2 * u3 + 3 * u2) * b[c] + td * (u3 - u2) * inTangent(k + 1)[c]);
      return rotation ? normalize(r) : r;
    }
    if (!rotation) return a.map((x, c) => x + (b[c] - x) * u);
    let d = a.reduce((acc, x, c) => acc + x * b[c], 0);
    const bb = d < 0 ? b.map((x) => -x) : b;
    d = Math.abs(d);
    if (d > 0.9999999) return normalize(a.map((x, c) => x + (bb[c] - x) * u));
    const w = Math.acos(d), sa = Math.sin((1 - u) * w) / Math.sin(w), sb = Math.sin(u * w) / Math.sin(w);
    return a.map((x, c) => sa * x + sb * bb[c]);
  }
  const tag = rotation ? "R" : "T";
  const line = (kind, time, v) => {
    const shown = rotation ? [v[3], v[0], v[1], v[2]] : v;  // w, x, y, z
    console.log([tag, kind, time, ...shown].join(","));
  };
  for (let k = 0; k < t.length; ++k) {
    line("key", t[k], value(k));
    if (k + 1 < t.length) line("mid", (t[k] + t[k + 1]) / 2, at(k, 0.5));
  }
}
channel("translation");
channel("rotation");
