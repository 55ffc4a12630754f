// The web page's frame rate per demo (a benchmark, not a test): each demo at 1280×800 in
// Debian's headless chromium, its scene rebuilt at a moving time and drawn every frame for a few
// seconds, with the time from navigation to the first frame drawn. Prints a Markdown table
// naming the WebGL renderer (SwiftShader: software, no GPU).
//
//   node tools/web/bench.mjs [--site build/web] [--seconds 3] [--size 1280x800]
import path from "node:path";
import { chromium } from "playwright-core";
import { launchChromium, serve } from "./serve.mjs";

const args = process.argv.slice(2);
const option = (name, fallback) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : fallback; };
const site = path.resolve(option("--site", "build/web"));
const seconds = Number(option("--seconds", "3"));
const size = option("--size", "1280x800");

const server = await serve(site);
const browser = await launchChromium(chromium);
const listing = await browser.newPage();
await listing.goto(server.url);
await listing.evaluate(() => window.quatviz.ready);
const demos = await listing.evaluate(() => window.quatviz.page.demos.map((d) => d.name));
const renderer = await listing.evaluate(() => {
  const gl = document.createElement("canvas").getContext("webgl2");
  const info = gl.getExtension("WEBGL_debug_renderer_info");
  return info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
});
await listing.close();

console.log(`WebGL renderer: ${renderer}; ${size}; ${seconds} s a demo; chromium ${browser.version()}`);
console.log("| demo | first frame (ms after navigation) | frames a second |");
console.log("| --- | --- | --- |");
for (const name of demos) {
  const page = await browser.newPage();
  const start = Date.now();
  await page.goto(`${server.url}?demo=${name}&size=${size}`);
  await page.evaluate(() => window.quatviz.ready);
  const first = Date.now() - start;
  const fps = await page.evaluate((s) => window.quatviz.measureFps(s), seconds);
  console.log(`| ${name} | ${first} | ${fps.toFixed(1)} |`);
  await page.close();
}
await browser.close();
await server.close();
