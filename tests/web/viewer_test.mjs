// SPDX-License-Identifier: Apache-2.0
// The browser part of web_viewer_test.sh: serves SITE_DIR (the site, streams/ beside viewer/) on
// 127.0.0.1, opens the viewer in headless Chromium and checks
//   a. viewer/?src=../streams/tube.ddm: the title's F, V, S, Q are the native decoder's (from
//      NATIVE_PC2), and the view's centre pixel is not the page's background;
//   b. the same stream through the file picker: the same title (it replaces what was open);
//   c. corrupt.ddm, d. truncated.ddm, e. a missing stream, f. the site in no-wasm/, which
//      lacks ddcodec-wasm.wasm: an error on the page and in the title (naming the reason), and
//      the tab still answers.
// Prints a FAIL line per failed check (what was expected, what was seen) and exits 1 after them.
// Usage: node viewer_test.mjs NPM_DIR CHROMIUM SITE_DIR NATIVE_PC2
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import {createRequire} from 'node:module';

const [npmDir, chromiumPath, siteDir, nativePc2] = process.argv.slice(2);
// playwright-core and pngjs live in the build tree (web_viewer_test.sh installs them there).
const require = createRequire(path.join(path.resolve(npmDir), 'package.json'));
const {chromium} = require('playwright-core');
const {PNG} = require('pngjs');

// How long the page may take to reach its final title, for any stream.
const TITLE_TIMEOUT_MS = 60000;
// The viewer's background (web/viewer/viewer.js BACKGROUND).
const BACKGROUND = [0x1c, 0x22, 0x30];
const RELATIVE_TOLERANCE = 1e-6;
// What Chromium needs to run as root in a container, quietly, and to render WebGL without a GPU
// (ANGLE on SwiftShader). Debian's Chromium 156 rendered with or without the last two; they
// are there for Chromiums that keep SwiftShader's WebGL behind them.
const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
];

// Lines start with the seconds since the start (where the time goes, should the test slow).
const startMs = Date.now();
function log(line) {
  console.log('[' + ((Date.now() - startMs) / 1000).toFixed(1) + ' s] ' + line);
}

const failures = [];
function check(condition, message) {
  if (!condition) {
    failures.push(message);
    log('FAIL: ' + message);
  }
  return condition;
}

// The native decoder's frames from a PC2 point cache; S and Q summed in float64 in the order
// the page sums them (frame by frame, vertex by vertex, x y z).
function nativeSums(file) {
  const data = fs.readFileSync(file);
  const magic = data.toString('latin1', 0, 12);
  if (magic !== 'POINTCACHE2\0') throw new Error(file + ' is not a PC2 file');
  const numPoints = data.readInt32LE(16);
  const numSamples = data.readInt32LE(28);
  const count = numSamples * numPoints * 3;
  if (data.length !== 32 + 4 * count) {
    throw new Error(file + ': ' + data.length + ' bytes, expected ' + (32 + 4 * count));
  }
  let sum = 0;
  let sumOfSquares = 0;
  for (let i = 0; i < count; ++i) {
    const x = data.readFloatLE(32 + 4 * i);
    sum += x;
    sumOfSquares += x * x;
  }
  return {frames: numSamples, vertices: numPoints, sum, sumOfSquares};
}

const MIME_TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8', '.wasm': 'application/wasm', '.md': 'text/plain',
};

// A static file server for the site, on a free port of 127.0.0.1.
function serve(root) {
  const server = http.createServer((request, response) => {
    const urlPath = decodeURIComponent(new URL(request.url, 'http://localhost').pathname);
    let file = path.join(root, path.normalize(urlPath));
    if (!file.startsWith(root)) {
      response.writeHead(403).end();
      return;
    }
    if (urlPath.endsWith('/')) file = path.join(file, 'index.html');
    fs.readFile(file, (error, body) => {
      if (error) {
        response.writeHead(404, {'Content-Type': 'text/plain'}).end('not found: ' + urlPath);
        return;
      }
      const type = MIME_TYPES[path.extname(file)] || 'application/octet-stream';
      response.writeHead(200, {'Content-Type': type, 'Cache-Control': 'no-store'}).end(body);
    });
  });
  return new Promise((resolve) => {
    server.listen(0, '127.0.0.1', () => resolve(server));
  });
}

const FINAL_TITLE = /^ddcodec: (error: |\d+ frames x \d+ vertices, sum )/;

// A promise's value, or `fallback` after ms (a hung page never answers page.evaluate).
function bounded(promise, ms, fallback) {
  let timer;
  const timeout = new Promise((resolve) => { timer = setTimeout(() => resolve(fallback), ms); });
  return Promise.race([promise.catch((e) => 'error ' + e.message), timeout])
      .finally(() => clearTimeout(timer));
}

// Waits (bounded) for the viewer's final title: all frames decoded, or an error.
async function finalTitle(page) {
  const noAnswer = '(no answer from the page)';
  try {
    await page.waitForFunction((pattern) => new RegExp(pattern).test(document.title),
                               FINAL_TITLE.source, {timeout: TITLE_TIMEOUT_MS, polling: 100});
  } catch (e) {
    return {timedOut: true, title: await bounded(page.title(), 5000, noAnswer)};
  }
  return {timedOut: false, title: await bounded(page.title(), 5000, noAnswer)};
}

function parseTitle(title) {
  const match = /^ddcodec: (\d+) frames x (\d+) vertices, sum (\S+), sumsq (\S+)$/.exec(title);
  if (match === null) return null;
  return {frames: Number(match[1]), vertices: Number(match[2]), sum: Number(match[3]),
          sumOfSquares: Number(match[4])};
}

function relativeDifference(a, b) {
  return Math.abs(a - b) / Math.max(Math.abs(a), Math.abs(b), Number.MIN_VALUE);
}

// The decoded-animation title against the native sums.
function checkSumsTitle(what, title, native) {
  const seen = parseTitle(title);
  const expected = 'ddcodec: ' + native.frames + ' frames x ' + native.vertices +
      ' vertices, sum S, sumsq Q';
  if (!check(seen !== null, what + ': expected the title "' + expected + '", saw "' + title +
                            '"')) {
    return;
  }
  check(seen.frames === native.frames,
        what + ': expected ' + native.frames + ' frames (dddec), the title says ' + seen.frames);
  check(seen.vertices === native.vertices,
        what + ': expected ' + native.vertices + ' vertices (dddec), the title says ' +
        seen.vertices);
  for (const [key, name] of [['sum', 'sum S'], ['sumOfSquares', 'sum of squares Q']]) {
    const difference = relativeDifference(seen[key], native[key]);
    check(difference <= RELATIVE_TOLERANCE,
          what + ': expected the ' + name + ' of dddec\'s coordinates, ' +
          native[key].toPrecision(10) + ', within relative ' + RELATIVE_TOLERANCE +
          '; the title says ' + seen[key] + ' (relative difference ' +
          difference.toExponential(2) + ')');
  }
}

// The tab must still run script after an error (no hung main thread).
async function checkAnswers(what, page) {
  const answer = await bounded(page.evaluate(() => 1 + 1), 5000, 'no answer within 5 s');
  check(answer === 2, what + ': expected the tab to answer page.evaluate(() => 1 + 1) with 2, ' +
                      'saw ' + answer);
}

// An error stream, in a tab of its own (a tab it hangs must not fail the next check): the error
// element shows a message matching `expected`, the title too, and the tab still answers.
async function checkError(what, browser, url, expected) {
  const page = await newPage(browser);
  try {
    await page.goto(url);
    const {timedOut, title} = await finalTitle(page);
    check(!timedOut && title.startsWith('ddcodec: error:'),
          what + ': expected a title "ddcodec: error: ..." within ' + TITLE_TIMEOUT_MS / 1000 +
          ' s, saw "' + title + '"' + (timedOut ? ' (timed out)' : ''));
    const shown = await bounded(page.evaluate(() => {
      const element = document.getElementById('error');
      return element !== null && element.checkVisibility() ? element.textContent :
                                                             '(no visible #error element)';
    }), 5000, '(no answer from the page)');
    check(expected.test(shown),
          what + ': expected an error message on the page matching ' + expected + ', saw "' +
          shown + '"');
    log(what + ': "' + title + '"');
    await checkAnswers(what, page);
  } finally {
    await bounded(page.close(), 5000, null);
  }
}

// A tab whose script errors and warnings are printed (what the page said, should a check fail).
async function newPage(browser) {
  const page = await browser.newPage({viewport: {width: 800, height: 600}});
  page.on('pageerror', (e) => log('page error: ' + e.message));
  page.on('console', (m) => {
    // SwiftShader's performance notes (e.g. on the screenshot's ReadPixels) are no news.
    if ((m.type() === 'error' || m.type() === 'warning') && !m.text().includes('GL Driver')) {
      log('console: ' + m.text());
    }
  });
  return page;
}

function pixel(png, x, y) {
  const i = 4 * (y * png.width + x);
  return [png.data[i], png.data[i + 1], png.data[i + 2]];
}

function isBackground(rgb) {
  return rgb.every((value, i) => Math.abs(value - BACKGROUND[i]) <= 2);
}

// The view's centre shows the mesh (the camera looks at the first frame's bounding sphere),
// its corner the background: WebGL really rendered, in the colour the test expects.
async function checkScreenshot(what, page, screenshotFile) {
  const png = PNG.sync.read(await page.locator('#view canvas').screenshot({path: screenshotFile}));
  const centre = pixel(png, png.width >> 1, png.height >> 1);
  const corner = pixel(png, 2, 2);
  check(isBackground(corner),
        what + ': expected the view\'s corner to be the background rgb(' + BACKGROUND +
        '), saw rgb(' + corner + ') (' + screenshotFile + ')');
  check(!isBackground(centre),
        what + ': expected the mesh at the view\'s centre, not the background rgb(' + BACKGROUND +
        '), saw rgb(' + centre + ') (' + screenshotFile + ')');
}

async function main() {
  const native = nativeSums(nativePc2);
  log('native (dddec): ' + native.frames + ' frames x ' + native.vertices +
              ' vertices, sum ' + native.sum.toPrecision(10) + ', sumsq ' +
              native.sumOfSquares.toPrecision(10));
  const root = path.resolve(siteDir);
  const server = await serve(root);
  const base = 'http://127.0.0.1:' + server.address().port;
  const browser = await chromium.launch({executablePath: chromiumPath, args: CHROMIUM_ARGS});
  log('Chromium ' + browser.version() + ' started');
  try {
    const page = await newPage(browser);

    // a. ?src=, relative to the page.
    const started = Date.now();
    await page.goto(base + '/viewer/?src=../streams/tube.ddm');
    const a = await finalTitle(page);
    log('a. ?src=: "' + a.title + '" after ' + (Date.now() - started) + ' ms');
    checkSumsTitle('a. ?src=../streams/tube.ddm', a.title, native);
    const gl = await page.evaluate(() => {
      const context = document.createElement('canvas').getContext('webgl2');
      const info = context && context.getExtension('WEBGL_debug_renderer_info');
      return info ? context.getParameter(info.UNMASKED_RENDERER_WEBGL) : String(context);
    });
    log('WebGL renderer: ' + gl);
    await checkScreenshot('a. screenshot', page, path.join(root, '..', 'screenshot.png'));

    // b. The file picker, on the same page: the second stream replaces the first.
    await page.evaluate(() => { document.title = 'test: picking a file'; });
    await page.locator('#file-input').setInputFiles(path.join(root, 'streams', 'tube.ddm'));
    const b = await finalTitle(page);
    log('b. file picker: "' + b.title + '"');
    check(b.title === a.title, 'b. file picker: expected the title of a., "' + a.title +
                               '", saw "' + b.title + '"' + (b.timedOut ? ' (timed out)' : ''));

    // g. The JS API gives the stream's frame times (none for tube.ddm, f / 12 s for timed.ddm).
    const times = await bounded(page.evaluate(async () => {
      const {DDCodec} = await import('../ddcodec.js');
      const result = {};
      for (const name of ['tube', 'timed']) {
        const buffer = await (await fetch('../streams/' + name + '.ddm')).arrayBuffer();
        const anim = await DDCodec.open(buffer);
        result[name] = Array.from(anim.frameTimes);
        anim.close();
      }
      return result;
    }), 30000, null);
    check(times !== null, 'g. frame times: expected an answer within 30 s, saw none');
    if (times !== null) {
      log('g. frame times: tube ' + times.tube.length + ', timed ' + times.timed.length +
          ' (last ' + times.timed[times.timed.length - 1] + ' s)');
      check(times.tube.length === 0,
            'g. tube.ddm: expected no frame times, saw ' + times.tube.length);
      const wrong = times.timed.findIndex((t, f) => Math.abs(t - f / 12) > 1e-6);
      check(times.timed.length === native.frames && wrong === -1,
            'g. timed.ddm: expected ' + native.frames + ' times f / 12 s, saw ' +
                times.timed.length + (wrong >= 0 ? ', frame ' + wrong + ' at ' +
                times.timed[wrong] + ' s' : ''));
    }

    // c., d., e. Streams the page must refuse, each with the decoder's or the fetch's reason.
    const viewer = base + '/viewer/?src=../streams/';
    await checkError('c. corrupt stream', browser, viewer + 'corrupt.ddm', /checksum|corrupt/i);
    await checkError('d. truncated stream', browser, viewer + 'truncated.ddm', /truncat|left/i);
    await checkError('e. missing stream', browser, viewer + 'missing.ddm', /404/);
    await checkError('f. site without its .wasm', browser,
                     base + '/no-wasm/viewer/?src=../../streams/tube.ddm',
                     /cannot fetch \S*\/no-wasm\/ddcodec-wasm\.wasm: HTTP 404/);
  } finally {
    await bounded(browser.close(), 10000, null);
    server.close();
  }
  if (failures.length > 0) {
    log(failures.length + ' check(s) failed');
    process.exit(1);
  }
}

// Whatever hangs (a Playwright call on a hung tab, Chromium itself), the test ends: each wait
// above is bounded, this bounds their sum.
const WATCHDOG_MS = 300000;
setTimeout(() => {
  log('FAIL: expected the checks to end within ' + WATCHDOG_MS / 1000 + ' s; they had not');
  process.exit(1);
}, WATCHDOG_MS).unref();

main().catch((e) => {
  log('FAIL: ' + (e && e.stack ? e.stack : e));
  process.exit(1);
});
