// Loads HTML files in Debian's headless Chromium (driven by playwright-core) and checks what a
// reader would see: the page loads from the file alone, every <img> decoded to a non-empty
// picture, and nothing was logged to the console as an error (nor thrown by a page script).
// usage: node check_html.mjs [--require-images] [--screenshot OUT.png] PAGE.html|DIR...
// (a folder stands for the .html files in it, in name order)
import { chromium } from 'playwright-core';
import { existsSync, readdirSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

let args = process.argv.slice(2);
let screenshot = null, requireImages = false;
for (;;) {
  if (args[0] === '--screenshot') { screenshot = args[1]; args.splice(0, 2); }
  else if (args[0] === '--require-images') { requireImages = true; args.shift(); }
  else break;
}
args = args.flatMap((a) => existsSync(a) && statSync(a).isDirectory()
  ? readdirSync(a).filter((f) => f.endsWith('.html')).sort().map((f) => join(a, f)) : [a]);
if (args.length === 0) { console.error('usage: node check_html.mjs [--require-images] [--screenshot OUT.png] PAGE.html|DIR... (no pages given or found)'); process.exit(2); }

const executablePath = ['/usr/bin/chromium', '/usr/bin/chromium-browser'].find(existsSync);
if (!executablePath) { console.error('check_html: Debian\'s chromium is not installed (scripts/setup.sh installs it)'); process.exit(2); }

const browser = await chromium.launch({ executablePath, args: ['--no-sandbox', '--disable-gpu'] });
let failures = 0;
for (const page of args) {
  const tab = await browser.newPage({ viewport: { width: 1100, height: 900 } });
  const problems = [];
  tab.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  tab.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  tab.on('requestfailed', (r) => problems.push(`request failed: ${r.url().slice(0, 80)}`));
  await tab.goto(pathToFileURL(resolve(page)).href, { waitUntil: 'load' });
  const images = await tab.$$eval('img', (imgs) => imgs.map((i) => ({
    alt: i.alt, ok: i.complete && i.naturalWidth > 0 && i.naturalHeight > 0, data: i.src.startsWith('data:image/png;base64,') })));
  for (const i of images) {
    if (!i.ok) problems.push(`image "${i.alt}" did not decode`);
    if (!i.data) problems.push(`image "${i.alt}" is not embedded as a data URL`);
  }
  if (requireImages && images.length === 0) problems.push('no images on the page');
  if (screenshot) await tab.screenshot({ path: screenshot, fullPage: true });
  console.log(`${problems.length ? 'FAIL' : 'ok'}  ${page}: ${images.length} images`);
  for (const p of problems) console.log(`      ${p}`);
  failures += problems.length ? 1 : 0;
  await tab.close();
}
await browser.close();
console.log(`${args.length - failures} passed, ${failures} failed`);
process.exit(failures ? 1 : 0);
