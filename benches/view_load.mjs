// Load time of the 3D view in Debian's headless chromium: the page's size, and the time
// from navigation start to its first drawn frame (data decoded, scene built, plots
// drawn), as the page measures it (performance.now() at its first render) and as the
// driver sees it (goto → first frame), over fresh pages of one browser.
//   bash scripts/main.sh && node benches/view_load.mjs [out/view.html] [loads]
import fs from 'node:fs';
import path from 'node:path';
import { launch, open } from '../tests/viewer/browser.mjs';

// Default: out/view.html of the repository (STEWART_ROOT, or the working directory).
const file = process.argv[2] || path.join(process.env.STEWART_ROOT || process.cwd(), 'out', 'view.html');
const loads = Number(process.argv[3] || 7);
if (!fs.existsSync(file)) throw new Error(`${file} is missing: bash scripts/main.sh writes it`);
const bytes = fs.statSync(file).size;
const browser = await launch();
const inPage = [], driver = [];
let runs = 0;
try {
  for (let i = 0; i < loads; i++) {
    const v = await open(browser.context, file);
    if (v.log.errors.length) throw new Error(`console errors: ${v.log.errors.join('; ')}`);
    inPage.push(await v.page.evaluate(() => window.__view.firstFrameMs));
    driver.push(v.ms);
    runs = await v.page.evaluate(() => window.__view.nRuns ?? document.getElementById('run').options.length);
    await v.page.close();
  }
} finally {
  await browser.close();
}
const median = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
console.log(`view: ${file}`);
console.log(`size: ${bytes} bytes (${(bytes / 2 ** 20).toFixed(2)} MiB), ${runs} runs`);
console.log(`first frame after navigation start (in page): median ${median(inPage).toFixed(0)} ms, max ${Math.max(...inPage).toFixed(0)} ms over ${loads} loads`);
console.log(`goto → first frame (driver):                  median ${median(driver).toFixed(0)} ms, max ${Math.max(...driver).toFixed(0)} ms`);
console.log(`target: < 2000 ms: ${Math.max(...inPage, ...driver) < 2000 ? 'met' : 'NOT met'}`);
