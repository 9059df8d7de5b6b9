// Debian's chromium (apt package chromium, /usr/bin/chromium) driven by playwright-core:
// headless, as root, a fresh profile, nothing that reaches the network by itself.
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
// WebGL runs on SwiftShader (ANGLE on Vulkan, software): chromium 156 falls back to it
// by itself with --disable-gpu; --enable-unsafe-swiftshader keeps that so where the
// automatic fallback is removed.
export const FLAGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--enable-unsafe-swiftshader',
];

// A browser context with its own new profile directory; close() removes the profile.
export async function launch() {
  if (!fs.existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} is missing: bash scripts/test.sh installs Debian's chromium`);
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'stewart-view-profile-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM, headless: true, args: FLAGS, viewport: { width: 1280, height: 760 },
  });
  return {
    context,
    async close() { await context.close(); fs.rmSync(profile, { recursive: true, force: true }); },
  };
}

// Open `file` in a new page, recording console errors, page errors and every request.
export async function open(context, file) {
  const page = await context.newPage();
  const log = { errors: [], requests: [] };
  page.on('console', (m) => { if (m.type() === 'error') log.errors.push(m.text()); });
  page.on('pageerror', (e) => log.errors.push(String(e)));
  page.on('request', (r) => log.requests.push(r.url()));
  const url = 'file://' + path.resolve(file);
  const t0 = performance.now();
  await page.goto(url);
  await page.waitForFunction(() => window.__view && window.__view.ready && window.__view.renders > 0, null, { timeout: 20000 });
  return { page, log, url, ms: performance.now() - t0 };
}

// Wait until the page has drawn the frame of its last change (two animation frames).
export async function settled(page) {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

// Move the time slider to sample k, as a user's drag does (an input event).
export async function slide(page, k) {
  await page.evaluate((v) => {
    const el = document.getElementById('time');
    el.value = String(v);
    el.dispatchEvent(new Event('input', { bubbles: true }));
  }, k);
  await settled(page);
}

// The page's data block, as the page itself reads it.
export function pageData(file) {
  const html = fs.readFileSync(file, 'utf8');
  const m = html.match(/<script type="application\/json" id="view-data">([\s\S]*?)<\/script>/);
  return JSON.parse(m[1]);
}

