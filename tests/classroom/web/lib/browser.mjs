// Headless Chromium (Debian's, through puppeteer-core: no browser download) with the flags that keep
// it off the closed network and give WebGL through SwiftShader, a fresh profile, a fixed window size.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { CHROMIUM, requireFromWeb } from './paths.mjs';

const puppeteer = requireFromWeb('puppeteer-core');

export const VIEWPORT = { width: 960, height: 600 };

export async function launchBrowser() {
  const profile = mkdtempSync(join(tmpdir(), 'c3d-chromium-'));
  const browser = await puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    userDataDir: profile,
    protocolTimeout: 60000,
    args: ['--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--enable-unsafe-swiftshader', '--use-angle=swiftshader',
      '--force-device-scale-factor=1', '--hide-scrollbars', '--font-render-hinting=none',
      `--window-size=${VIEWPORT.width},${VIEWPORT.height}`],
  });
  return {
    browser,
    async newPage(log) {
      const page = await browser.newPage();
      // A page in the background gets no animation frames, and puppeteer's click waits for one:
      // front(page) before driving a page with the mouse or the keyboard.
      await page.setViewport(VIEWPORT);
      page.errors = [];   // uncaught exceptions in the page: a test expects none
      page.on('pageerror', (e) => { page.errors.push(e.message); log?.(`page error: ${e.message}`); });
      page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warn') log?.(`console ${m.type()}: ${m.text()}`); });
      return page;
    },
    async close() {
      await browser.close().catch(() => {});
      rmSync(profile, { recursive: true, force: true });
    },
  };
}
