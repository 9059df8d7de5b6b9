// A screenshot of the 3D view for the README: one run at one time.
//   node tests/viewer/screenshot.mjs out/view.html PDFC_all 1.6 docs/view.png
import path from 'node:path';
import { launch, open, pageData, slide } from './browser.mjs';

const [file, name, time, png] = process.argv.slice(2);
const browser = await launch();
try {
  const { page, log } = await open(browser.context, file);
  const runs = pageData(file).runs;
  const index = runs.findIndex((r) => r.name === name);
  if (index < 0) throw new Error(`no run ${name} in ${file} (runs: ${runs.map((r) => r.name).join(', ')})`);
  await page.selectOption('#run', String(index));
  await slide(page, Math.round(Number(time) / runs[index].dt));
  await page.screenshot({ path: path.resolve(png) });
  if (log.errors.length) throw new Error(log.errors.join('; '));
} finally {
  await browser.close();
}
