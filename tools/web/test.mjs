// The web page's tests in Debian's headless chromium (software WebGL), for every demo:
//  - the page loads with no console error and draws a picture that is not blank;
//  - the picture matches the native headless render of the same demo at the same size (both
//    averaged over 4×4 blocks, as their antialiasing differs): mean difference and the share of
//    blocks that differ by more than 0.2 within the bounds below;
//  - drawn with the renderer's 4 samples (the path a GPU takes), it matches the native render too
//    and differs from the 1-sample picture;
//  - changing one control through its widget changes the picture;
//  - a fresh page at the page's URL (which now holds the change), with an unknown parameter and
//    a bad camera added, draws the same picture and names the two bad parameters;
//  - the render command shown holds the change.
// And once: a demo's keyframe list edited (add, ctrl-drag on the trackball, delete); a 3D panel
// orbited by a drag, reproduced from its URL's camera and reset; a bad time and size;
// an unknown demo lists the demos; the index shows every demo with its thumbnail.
//
//   node tools/web/test.mjs --site build/web --quatviz build/dev/apps/quatviz/quatviz [--only NAME,...]
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { chromium } from "playwright-core";
import { launchChromium, serve } from "./serve.mjs";

const args = process.argv.slice(2);
const option = (name, fallback) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : fallback; };
const site = path.resolve(option("--site", "build/web"));
const quatviz = path.resolve(option("--quatviz", "build/dev/apps/quatviz/quatviz"));
const only = option("--only", "");
const [width, height] = [640, 400];
// Tolerances, from the differences measured between the two renderers (docs/web.md): the same
// geometry and shaders, different rasterizers and antialiasing.
const kMeanBound = 0.02, kBlockBound = 0.03, kBlockDiff = 0.2;

for (const [what, p] of [["the site (scripts/web builds it)", path.join(site, "quatviz.wasm")], ["the native quatviz", quatviz]])
  if (!fs.existsSync(p)) { console.error(`web tests: ${what} is missing: ${p}`); process.exit(1); }

const natives = fs.mkdtempSync(path.join(os.tmpdir(), "quatviz-web-"));
const server = await serve(site, { "/native/": natives });
const browser = await launchChromium(chromium);
// The demos as the module lists them; the native build renders the same ones.
const listing = await browser.newPage();
await listing.goto(server.url);
await listing.evaluate(() => window.quatviz.ready);
const demos = await listing.evaluate(() => window.quatviz.page.demos);
await listing.close();
const names = demos.map((d) => d.name).filter((n) => !only || only.split(",").includes(n));
execFileSync(quatviz, ["gallery", "--out", natives, "--size", `${width}x${height}`, "--only", names.join(",")]);
let failures = 0;
const fail = (demo, what) => { failures++; console.log(`FAIL ${demo}: ${what}`); };

// The canvas (and optionally a native PNG) averaged over 4×4 blocks, in [0, 1].
async function blocks(page, nativeUrl) {
  return page.evaluate(async (url) => {
    const canvas = document.getElementById("canvas");
    const w = canvas.width, h = canvas.height, k = 4;
    const pixels = (source) => {
      const c = document.createElement("canvas");
      c.width = w, c.height = h;
      const g = c.getContext("2d");
      g.drawImage(source, 0, 0, w, h);
      return g.getImageData(0, 0, w, h).data;
    };
    const average = (data) => {
      const out = new Float32Array((w / k) * (h / k) * 3);
      for (let y = 0; y < h; y++)
        for (let x = 0; x < w; x++)
          for (let c = 0; c < 3; c++) out[(Math.floor(y / k) * (w / k) + Math.floor(x / k)) * 3 + c] += data[(y * w + x) * 4 + c] / (255 * k * k);
      return Array.from(out);
    };
    const result = { page: average(pixels(canvas)) };
    if (url) {
      const img = new Image();
      img.src = url;
      await img.decode();
      result.native = average(pixels(img));
    }
    return result;
  }, nativeUrl ?? null);
}

function difference(a, b) {
  let sum = 0, over = 0;
  for (let i = 0; i < a.length; i += 3) {
    const d = Math.max(Math.abs(a[i] - b[i]), Math.abs(a[i + 1] - b[i + 1]), Math.abs(a[i + 2] - b[i + 2]));
    sum += d;
    if (d > kBlockDiff) over++;
  }
  return { mean: sum / (a.length / 3), share: over / (a.length / 3) };
}

// The share of blocks that are not the background (the top-left block's colour).
function coverage(a) {
  let n = 0;
  for (let i = 0; i < a.length; i += 3) if (Math.abs(a[i] - a[0]) + Math.abs(a[i + 1] - a[1]) + Math.abs(a[i + 2] - a[2]) > 0.05) n++;
  return n / (a.length / 3);
}

async function open(url) {
  const page = await browser.newPage();
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(url);
  await page.evaluate(() => window.quatviz.ready);
  return { page, errors };
}

const message = (page) => page.evaluate(() => { const m = document.getElementById("message"); return m.hidden ? "" : m.textContent; });

for (const name of names) {
  const failuresBefore = failures;
  const base = `${server.url}?demo=${name}&size=${width}x${height}`;
  const { page, errors } = await open(base);
  const first = await blocks(page, `/native/${name}.png`);
  if (errors.length) fail(name, `console errors: ${errors.join(" | ")}`);
  if ((await message(page)) !== "") fail(name, `a message on a good URL: ${await message(page)}`);
  const cover = coverage(first.page);
  if (!(cover > 0.01)) fail(name, `the canvas is blank (${(cover * 100).toFixed(2)}% drawn)`);
  const native = difference(first.page, first.native);
  if (!(native.mean <= kMeanBound && native.share <= kBlockBound))
    fail(name, `differs from the native render: mean ${native.mean.toFixed(4)}, ${(native.share * 100).toFixed(2)}% of blocks over ${kBlockDiff}`);

  // The path a GPU takes (the page multisamples where WebGL is not software): the renderer's
  // 4-sample target, resolved and copied to the canvas, draws the same picture, antialiased.
  const multisampled = await page.evaluate(([w, h]) => {
    const m = window.quatviz.page.module;
    m.ccall("qv_set_samples", null, ["number"], [4]);
    const drawn = m.ccall("qv_draw", "number", ["number", "number"], [w, h]);
    m.ccall("qv_set_samples", null, ["number"], [1]);
    return drawn ? "" : m.ccall("qv_error", "string", [], []);
  }, [width, height]);
  if (multisampled !== "") fail(name, `drawing with 4 samples: ${multisampled}`);
  const msaa = (await blocks(page)).page;
  const msaaNative = difference(msaa, first.native);
  if (!(msaaNative.mean <= kMeanBound && msaaNative.share <= kBlockBound))
    fail(name, `with 4 samples, differs from the native render: mean ${msaaNative.mean.toFixed(4)}, ${(msaaNative.share * 100).toFixed(2)}% of blocks over ${kBlockDiff}`);
  if (!(difference(msaa, first.page).mean > 0)) fail(name, "drawing with 4 samples changed no pixel: no multisampling took place");

  // One control changed through its widget: a choice to another choice, a toggle flipped, or a
  // number moved a quarter of its range.
  const changed = await page.evaluate(() => {
    for (const p of window.quatviz.page.demo.params) {
      const box = document.querySelector(`.control[data-param="${p.name}"]`);
      if (p.kind === "choice" && p.choices.length > 1) {
        const s = box.querySelector("select");
        s.value = p.choices.find((c) => c !== s.value);
        s.dispatchEvent(new Event("change"));
        return p.name;
      }
      if (p.kind === "toggle") {
        const c = box.querySelector("input[type=checkbox]");
        c.checked = !c.checked;
        c.dispatchEvent(new Event("change"));
        return p.name;
      }
      if (p.kind === "number") {
        const r = box.querySelector("input[type=range]");
        const v = Number(r.value), span = p.max - p.min;
        r.value = String(v + span / 4 <= p.max ? v + span / 4 : v - span / 4);
        r.dispatchEvent(new Event("input"));
        return p.name;
      }
    }
    return null;
  });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const after = (await blocks(page)).page;
  if (changed === null) fail(name, "no control to change");
  else if (!(difference(after, first.page).mean > 1e-4)) fail(name, `changing ${changed} left the picture as it was`);
  if ((await message(page)) !== "") fail(name, `changing ${changed}: ${await message(page)}`);

  // The URL now holds the change: a fresh page at it draws the same picture, and the unknown
  // parameter and the bad camera added to it are named above that picture.
  const url = page.url();
  if (changed && !decodeURIComponent(url).includes(`set=${changed}=`)) fail(name, `the URL does not hold ${changed}: ${url}`);
  await page.close();
  const again = await open(`${url}&set=no-such-param=1&camera=9=oops`);
  const reloaded = (await blocks(again.page)).page;
  const same = difference(reloaded, after);
  if (!(same.mean < 1e-3)) fail(name, `the URL ${url} draws another picture (mean difference ${same.mean.toFixed(4)})`);
  if (!(coverage(reloaded) > 0.01)) fail(name, "bad URL parameters leave the canvas blank");
  const said = await message(again.page);
  if (!said.includes("no-such-param") || !said.includes("camera=9=oops")) fail(name, `bad URL parameters show no clear message: '${said}'`);
  const command = await again.page.evaluate(() => document.getElementById("command").textContent);
  if (changed && !command.includes(`--set ${changed}=`) && !command.includes(`--set '${changed}=`))
    fail(name, `the render command does not hold ${changed}: ${command}`);
  await again.page.close();
  if (failures === failuresBefore)
    console.log(`ok ${name}: native mean ${native.mean.toFixed(4)} (4 samples: ${msaaNative.mean.toFixed(4)}), ${(native.share * 100).toFixed(2)}% of blocks over ${kBlockDiff}; ${changed} changes it; the URL reproduces it`);
}

// The keyframe list of a demo that has one: add a key, turn it by ctrl-dragging on the picture
// (the virtual trackball), delete it; the list, the picture and the URL follow.
const keyed = demos.find((d) => names.includes(d.name) && d.params.some((p) => p.kind === "keys"));
if (keyed) {
  const { page, errors } = await open(`${server.url}?demo=${keyed.name}&size=${width}x${height}`);
  const keys = () => page.evaluate(() => JSON.parse(window.quatviz.page.module.ccall("qv_keys", "string", [], [])));
  const frame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const before = await keys();
  await page.click(".keys button:text('add a key after the selected one')");
  const added = await keys();
  const rows = await page.locator(".keys table tr").count() - 1;
  if (added.keys.length !== before.keys.length + 1 || rows !== added.keys.length)
    fail(keyed.name, `adding a key: ${before.keys.length} keys became ${added.keys.length} (${rows} rows shown)`);
  await frame();
  const picture = (await blocks(page)).page;
  const box = await page.locator("#canvas").boundingBox();
  await page.keyboard.down("Control");
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 80, box.y + box.height / 2 + 30, { steps: 6 });
  await page.mouse.up();
  await page.keyboard.up("Control");
  await frame();
  const turned = await keys();
  const k = turned.selected;
  const moved = Math.hypot(...turned.keys[k].slice(1).map((v, j) => v - added.keys[k][j + 1]));
  if (!(moved > 1e-3)) fail(keyed.name, `ctrl-dragging left the selected key ${k + 1} where it was`);
  if (!(difference((await blocks(page)).page, picture).mean > 1e-4)) fail(keyed.name, "turning a key left the picture as it was");
  const keyName = keyed.params.find((p) => p.kind === "keys").name;
  if (!decodeURIComponent(page.url()).includes(`set=${keyName}=`)) fail(keyed.name, `the URL does not hold the keys: ${page.url()}`);
  await page.locator(".keys table tr").last().locator("button[title=delete]").click();
  if ((await keys()).keys.length !== added.keys.length - 1) fail(keyed.name, "deleting a key did not remove it");
  if (errors.length) fail(keyed.name, `console errors while editing keys: ${errors.join(" | ")}`);
  await page.close();
  console.log(`ok ${keyed.name} keys: added (${added.keys.length}), turned by ${moved.toFixed(3)}, deleted`);
}

// The camera: a drag orbits a 3D panel, the URL holds the camera, and a fresh page at it draws
// the same picture; "reset view" gives back the demo's own. On s3-projection, whose middle panel
// orbits (2D demos such as s1-projection have no camera to turn).
const turnable = names.includes("s3-projection") ? "s3-projection" : null;
if (!turnable) console.log("camera test skipped: it runs on s3-projection, which --only leaves out");
else {
  const { page, errors } = await open(`${server.url}?demo=${turnable}&size=${width}x${height}`);
  const frame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const failuresBefore = failures;
  const start = (await blocks(page)).page;
  const box = await page.locator("#canvas").boundingBox();
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.5 + 60, box.y + box.height * 0.5 + 25, { steps: 6 });
  await page.mouse.up();
  await frame();
  const orbited = (await blocks(page)).page;
  const url = page.url();
  if (!(difference(orbited, start).mean > 1e-4)) fail(turnable, "dragging on the canvas left the picture as it was");
  if (!/camera=\d+=/.test(decodeURIComponent(url))) fail(turnable, `the URL does not hold the camera: ${url}`);
  const again = await open(url);
  const same = difference((await blocks(again.page)).page, orbited);
  if (!(same.mean < 1e-3)) fail(turnable, `the camera in ${url} draws another picture (mean difference ${same.mean.toFixed(4)})`);
  await again.page.close();
  await page.click("#reset-view");
  await frame();
  if (!(difference((await blocks(page)).page, start).mean < 1e-3)) fail(turnable, "reset view does not give back the demo's camera");
  if (errors.length) fail(turnable, `console errors while orbiting: ${errors.join(" | ")}`);
  await page.close();
  if (failures === failuresBefore) console.log(`ok ${turnable} camera: orbited, held by the URL (mean difference ${same.mean.toFixed(5)} on reload), reset`);
}

{
  const { page } = await open(`${server.url}?demo=${names[0]}&time=soon&size=12x5000`);
  const said = await message(page);
  if (!said.includes("time=soon") || !said.includes("size=12x5000")) fail(names[0], `a bad time and size show '${said}'`);
  if (!(coverage((await blocks(page)).page) > 0.01)) fail(names[0], "bad URL parameters leave the canvas blank");
  await page.close();
}

if (!only) {
  const { page } = await open(`${server.url}?demo=no-such-demo`);
  const said = await message(page);
  if (!said.includes("no such demo") || !said.includes("s1-projection")) fail("index", `an unknown demo shows '${said}'`);
  const cards = await page.evaluate(async () => {
    const imgs = [...document.querySelectorAll(".card img")];
    for (const i of imgs) i.loading = "eager";  // the page loads them as they scroll into view
    await Promise.all(imgs.map((i) => i.decode().catch(() => null)));
    return imgs.map((i) => ({ demo: i.closest(".card").dataset.demo, loaded: i.naturalWidth > 0 }));
  });
  if (cards.length !== demos.length) fail("index", `${cards.length} cards for ${demos.length} demos`);
  for (const c of cards) if (!c.loaded) fail("index", `the thumbnail of ${c.demo} does not load`);
  await page.close();
  console.log(`ok index: ${cards.length} demos with thumbnails; an unknown demo is named`);
}

await browser.close();
await server.close();
fs.rmSync(natives, { recursive: true, force: true });
console.log(failures ? `web tests: ${failures} failed` : `web tests: ${names.length} demos passed`);
process.exit(failures ? 1 : 0);
