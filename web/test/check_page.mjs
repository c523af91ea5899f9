// Opens a telecosim page in headless Chromium and reports what it shows:
//   node check_page.mjs PAGE.html TIMES_JSON SCREENSHOT.png
// prints one JSON object: console errors, the scene's state at each time
// (joint values and the boom tip), pixel statistics of the machine's
// bounding box, and how long the page took to be ready (ready_ms). The C++
// test (tests/web/) compares them with the CSV and with forward kinematics
// of its own.
import puppeteer from 'puppeteer-core';
import { pathToFileURL } from 'node:url';

const [page_path, times_json, screenshot] = process.argv.slice(2);
const times = JSON.parse(times_json);
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
         '--window-size=1280,900'],
});
const errors = [];
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  const opened = Date.now();
  await page.goto(page_path.startsWith('http') ? page_path : pathToFileURL(page_path).href,
                  { waitUntil: 'load', timeout: 120000 });
  await page.waitForFunction('window.telecosim && window.telecosim.ready', { timeout: 120000 });
  const ready_ms = Date.now() - opened;  // loading, decoding, first frame
  const states = [];
  for (const t of times) {
    states.push(await page.evaluate((t) => { window.telecosim.seek(t); return window.telecosim.state(0); }, t));
  }
  const pixels = await page.evaluate(() => window.telecosim.pixelStatistics(0));
  if (screenshot) await page.screenshot({ path: screenshot });
  process.stdout.write(JSON.stringify({ errors, ready_ms, states, pixels }) + '\n');
} finally {
  await browser.close();
}
