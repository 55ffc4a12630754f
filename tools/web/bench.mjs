// The web page's frame rate per demo (a benchmark, not a test): each demo at 1280×800 in
// Debian's headless chromium, its scene rebuilt at a moving time and drawn every frame for a few
// seconds (the page's frame rate, compositing and the display's 60 Hz included), then the
// median time of one frame drawn and waited for (the rendering alone), and the time from
// navigation to the first frame drawn. Each demo opens in a new page (a fresh browser context:
// nothing cached), and the clock starts once the browser is idle after opening it, as in a
// window that a person opened before typing the address. Prints a Markdown table naming the
// WebGL renderer (SwiftShader: software, no GPU).
//
//   node tools/web/bench.mjs [--site build/web] [--seconds 3] [--size 1280x800] [--only a,b]
//                            [--still: the same picture every frame, no scene rebuilt]
//                            [--browser-ui: keep headless chromium's omnibox popup (serve.mjs)]
import path from "node:path";
import { chromium } from "playwright-core";
import { launchChromium, serve, waitForIdleBrowser } from "./serve.mjs";

const args = process.argv.slice(2);
const option = (name, fallback) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : fallback; };
const site = path.resolve(option("--site", "build/web"));
const seconds = Number(option("--seconds", "3"));
const size = option("--size", "1280x800");
const still = args.includes("--still");
const only = option("--only", "");
const browserUi = args.includes("--browser-ui");

const server = await serve(site);
const browser = await launchChromium(chromium, { browserUi });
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

console.log(`WebGL renderer: ${renderer}; ${size}; ${seconds} s a demo; chromium ${browser.version()}${browserUi ? "; omnibox popup kept" : ""}`);
console.log("| demo | first frame (ms after navigation) | frames a second | one frame drawn (ms, median of 30) |");
console.log("| --- | --- | --- | --- |");
for (const name of demos.filter((d) => !only || only.split(",").includes(d))) {
  const page = await browser.newPage();
  await waitForIdleBrowser(browser);
  const start = Date.now();
  await page.goto(`${server.url}?demo=${name}&size=${size}`);
  await page.evaluate(() => window.quatviz.ready);
  const first = Date.now() - start;
  const fps = await page.evaluate(([s, k]) => window.quatviz.measureFps(s, k), [seconds, still]);
  const frame = await page.evaluate(() => window.quatviz.frameTime(30));
  console.log(`| ${name} | ${first} | ${fps.toFixed(1)} | ${frame.toFixed(1)} |`);
  await page.close();
}
await browser.close();
await server.close();
