// A static file server on 127.0.0.1 for the page's tests and benchmark: the site's folder at /,
// and extra folders at their own prefixes (the native renders at /native/).
import fs from "node:fs";
import http from "node:http";
import path from "node:path";

const types = {
  ".html": "text/html; charset=utf-8", ".js": "text/javascript", ".mjs": "text/javascript", ".wasm": "application/wasm",
  ".css": "text/css", ".png": "image/png", ".json": "application/json",
};

/// Serves `root` (and each {prefix: folder} of `mounts`) on a free port; resolves to {url, close}.
export async function serve(root, mounts = {}) {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, "http://localhost");
    let base = root, rel = decodeURIComponent(url.pathname);
    for (const [prefix, folder] of Object.entries(mounts)) {
      if (rel.startsWith(prefix)) { base = folder; rel = rel.slice(prefix.length - 1); }
    }
    let file = path.join(base, path.normalize(rel));
    if (!file.startsWith(path.resolve(base))) { res.writeHead(403); res.end(); return; }
    if (file.endsWith(path.sep)) file = path.join(file, "index.html");
    fs.readFile(file, (err, data) => {
      if (err) { res.writeHead(404); res.end(); return; }
      res.writeHead(200, { "content-type": types[path.extname(file)] ?? "application/octet-stream" });
      res.end(data);
    });
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  return { url: `http://127.0.0.1:${server.address().port}/`, close: () => new Promise((r) => server.close(r)) };
}

/// Debian's chromium, headless, as it runs where there is no GPU: WebGL on SwiftShader (which
/// recent Chrome lends only with --enable-unsafe-swiftshader) and the page composited in
/// software. (--use-angle=swiftshader would instead treat SwiftShader as a GPU and composite and
/// rasterize the whole page on it too, a configuration no user has, at half the frame rate.)
///
/// Headless chromium 156 builds, for every new page (a window of its own), that window's omnibox
/// popup: two WebUI pages (chrome://omnibox-popup.top-chrome/) in a renderer of their own, about
/// 1.3 s of one core in the 1.5 s after the page opens, which on a 2-core machine competes with
/// the page under test. A person's browser builds it when the window opens, before an address
/// is typed, and a headless window shows no omnibox; so it is switched off unless `browserUi`.
/// QUATVIZ_CHROMIUM_FLAGS adds flags, e.g. "--use-angle=swiftshader" to compare.
export async function launchChromium(chromium, { browserUi = false } = {}) {
  const extra = (process.env.QUATVIZ_CHROMIUM_FLAGS ?? "").split(" ").filter(Boolean);
  const ui = browserUi ? [] : ["--disable-features=WebUIOmniboxPopup,WebUIOmniboxFullPopup,WebUIOmniboxAimPopup"];
  return chromium.launch({
    executablePath: process.env.QUATVIZ_CHROMIUM ?? "/usr/bin/chromium",
    args: ["--enable-unsafe-swiftshader", "--no-sandbox", ...ui, ...extra],
  });
}

/// Waits until the browser's processes together use under a tenth of one core over 250 ms (at
/// most `limitMs`): a new page's own start-up done, as in a window that a person has opened
/// before typing an address. Resolves to the milliseconds waited.
export async function waitForIdleBrowser(browser, limitMs = 10000) {
  const cdp = await browser.newBrowserCDPSession();
  const cpu = async () => (await cdp.send("SystemInfo.getProcessInfo")).processInfo.reduce((s, p) => s + p.cpuTime, 0);
  const start = Date.now();
  let before = await cpu();
  while (Date.now() - start < limitMs) {
    await new Promise((r) => setTimeout(r, 250));
    const now = await cpu();
    if (now - before < 0.025) break;
    before = now;
  }
  await cdp.detach();
  return Date.now() - start;
}
