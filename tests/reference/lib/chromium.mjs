// Headless Debian Chromium driven by puppeteer-core, with the reference page open: one browser for many renders,
// since starting Chromium costs more than a small render does.
import puppeteer from 'puppeteer-core';
import { startServer, fsUrl } from './static-server.mjs';

export const chromiumPath = process.env.BREACH_CHROMIUM || '/usr/bin/chromium';

// Headless (puppeteer's `headless: true`), WebGL 2 on SwiftShader (software Vulkan under ANGLE): no GPU or display
// needed, the same rasteriser on every machine. --enable-unsafe-swiftshader: newer Chromium refuses the SwiftShader
// WebGL fallback without it. --no-sandbox: the tests run as root, where Chromium's sandbox will not start.
const chromiumArgs = ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--force-device-scale-factor=1'];

// Opens Chromium and the page; resolves to { render(job), close(), gl } (gl: the page's WebGL renderer string).
export async function openSession() {
  const server = await startServer();
  let browser = null;
  try {
    browser = await puppeteer.launch({ executablePath: chromiumPath, headless: true, args: chromiumArgs,
                                       defaultViewport: { width: 64, height: 64, deviceScaleFactor: 1 } });
    const page = await browser.newPage();
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(String(e && e.message ? e.message : e)));
    page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });
    await page.goto(`${server.origin}/ref/page/index.html`, { waitUntil: 'load' });
    await page.waitForFunction('window.breachReference !== undefined', { timeout: 30000 });
    const gl = await page.evaluate('window.breachReference.glRenderer()');
    return {
      gl,
      // job: { scene (path), mode, width, height, camera ({eye, target, yfov, znear, zfar} or 'auto') }.
      // Resolves to { png (Buffer), camera (the one drawn with), warnings }.
      async render(job) {
        pageErrors.length = 0;
        const sceneUrl = fsUrl(server.origin, job.scene);
        const r = await page.evaluate((j) => window.breachReference.render(j), { ...job, scene: sceneUrl });
        if (r.error) throw new Error(`${job.scene}: ${r.error}`);
        return { png: Buffer.from(r.png, 'base64'), camera: r.camera, warnings: [...r.warnings, ...pageErrors] };
      },
      async close() {
        await browser.close();
        await server.close();
      },
    };
  } catch (e) {
    if (browser) await browser.close().catch(() => {});
    await server.close();
    throw e;
  }
}
