// A screenshot of the 3D view for the README and docs/: the page opened with a URL hash
// (the view's state: runs, time, leg, magnification, camera), optionally a window size
// and a point of a plot hovered (plot id and fraction of its width).
//   node tests/viewer/screenshot.mjs out/view.html '#runs=AFLC_heave,PDFC_heave&t=2.5&k=50' docs/view.png [1280x800] [pose:0.6]
import path from 'node:path';
import { launch, settled } from './browser.mjs';

const [file, hash, png, size = '1280x800', hover] = process.argv.slice(2);
const [width, height] = size.split('x').map(Number);
const browser = await launch();
try {
  const page = await browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.setViewportSize({ width, height });
  await page.goto(`file://${path.resolve(file)}${hash}`);
  await page.waitForFunction(() => window.__view && window.__view.ready && window.__view.renders > 0);
  await settled(page);
  if (hover) {
    const [id, at] = hover.split(':');
    const over = page.locator(`#plot-${id} .u-over`);
    await over.scrollIntoViewIfNeeded();
    const b = await over.boundingBox();
    await page.mouse.move(b.x + Number(at) * b.width, b.y + 0.5 * b.height);
    await settled(page);
  }
  await page.screenshot({ path: path.resolve(png) });
  if (errors.length) throw new Error(errors.join('; '));
} finally {
  await browser.close();
}
