// Opens a telecosim page in headless Chromium and reports what it shows:
//   node check_page.mjs PAGE.html TIMES_JSON SCREENSHOT.png
// prints one JSON object: console errors, the scene's state at each time
// (joint values and the boom tip), pixel statistics of the screenshot
// inside the machine's bounding box, and how long the page took to be
// ready (ready_ms). The C++
// test (tests/web/) compares them with the CSV and with forward kinematics
// of its own.
import puppeteer from 'puppeteer-core';
import { writeFileSync } from 'node:fs';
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
  await page.setViewport({ width: 1280, height: 900, deviceScaleFactor: 1 });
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
  // The screenshot, and pixel statistics of it inside the machine's
  // projected bounding box: how many pixels differ from the scene's
  // background, how many are coloured (the grid and the background are
  // grey), and the spread of their brightness (a blank or one-colour
  // picture has none of these).
  const png = await page.screenshot({ encoding: 'base64' });
  if (screenshot) writeFileSync(screenshot, Buffer.from(png, 'base64'));
  const pixels = await page.evaluate(async (png) => {
    const box = window.telecosim.machineBox(0);
    const image = new Image();
    image.src = `data:image/png;base64,${png}`;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width;
    canvas.height = image.height;
    const g = canvas.getContext('2d');
    g.drawImage(image, 0, 0);
    const w = Math.max(0, box.x1 - box.x0);
    const h = Math.max(0, box.y1 - box.y0);
    const data = w && h ? g.getImageData(box.x0, box.y0, w, h).data : [];
    const background = [0xf4, 0xf6, 0xf8];
    let drawn = 0;
    let coloured = 0;
    let sum = 0;
    let sum2 = 0;
    for (let i = 0; i < data.length; i += 4) {
      const d = Math.abs(data[i] - background[0]) + Math.abs(data[i + 1] - background[1]) +
                Math.abs(data[i + 2] - background[2]);
      const luma = 0.299 * data[i] + 0.587 * data[i + 1] + 0.114 * data[i + 2];
      if (d > 30) ++drawn;
      // The machine's paint; the grid and the background are grey.
      if (Math.max(data[i], data[i + 1], data[i + 2]) - Math.min(data[i], data[i + 1], data[i + 2]) > 40) ++coloured;
      sum += luma;
      sum2 += luma * luma;
    }
    const n = data.length / 4;
    const mean = n ? sum / n : 0;
    return {
      box: [box.x0, box.y0, box.x1, box.y1],
      pixels: n,
      drawn_fraction: n ? drawn / n : 0,
      coloured_fraction: n ? coloured / n : 0,
      luma_std: n ? Math.sqrt(Math.max(0, sum2 / n - mean * mean)) : 0,
    };
  }, png);
  process.stdout.write(JSON.stringify({ errors, ready_ms, states, pixels }) + '\n');
} finally {
  await browser.close();
}
