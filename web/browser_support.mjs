// What the browser tests share: starting a coral process that prints its dashboard URL, launching
// Debian's Chromium through playwright-core with the flags this machine needs, and reading the
// robots' positions off the page.
import { spawn } from 'node:child_process';
import { chromium } from 'playwright-core';

/// Spawns `coral ARGS` and resolves with [process, url] once it prints "dashboard http(s)://…/".
export function startWithDashboard(coral, args, deadline) {
  return new Promise((resolve, reject) => {
    const child = spawn(coral, args, { stdio: ['ignore', 'pipe', 'inherit'] });
    let out = '';
    const timer = setTimeout(() => reject(new Error(`coral ${args[0]} printed no dashboard URL: ${out}`)), deadline);
    child.stdout.on('data', (chunk) => {
      out += chunk;
      const m = out.match(/dashboard (https?:\/\/127\.0\.0\.1:\d+\/)/);
      if (m) { clearTimeout(timer); resolve([child, m[1]]); }
    });
    child.on('exit', (code) => reject(new Error(`coral ${args[0]} exited with ${code}: ${out}`)));
  });
}

/// Headless Chromium (/usr/bin/chromium) with a fresh profile in `profile`; `options` adds
/// playwright context options (e.g. ignoreHTTPSErrors for a test's self-signed certificate).
export function launchBrowser(profile, options = {}) {
  return chromium.launchPersistentContext(profile, {
    ...options,
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1360, height: 1120 },
  });
}

/// Opens `url` in the browser and waits until the page's event stream is live; returns the page
/// and the list that collects its errors.
export async function openDashboard(browser, url, timeout) {
  const page = browser.pages()[0] || await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForSelector('#status.live', { timeout });
  return [page, errors];
}

/// {robot id: [x, y]} as the page's robot table shows them.
export function robotPositions(page) {
  return page.$$eval('#robots tr[data-robot]', (rows) =>
    Object.fromEntries(rows.map((r) => [r.dataset.robot, [Number(r.dataset.x), Number(r.dataset.y)]])));
}

/// Waits until some robot is more than `distance` away from where `before` had it.
export function waitForMovement(page, before, distance, timeout) {
  return page.waitForFunction(([b, d]) => [...document.querySelectorAll('#robots tr[data-robot]')].some((r) => {
    const [x, y] = b[r.dataset.robot];
    return Math.hypot(Number(r.dataset.x) - x, Number(r.dataset.y) - y) > d;
  }), [before, distance], { timeout });
}

/// Waits for a conversation whose id starts with `prefix` and whose performatives begin
/// "request agree inform", and returns its id.
export async function waitForRequestAgreeInform(page, prefix, timeout) {
  const handle = await page.waitForFunction((p) => {
    const byConversation = {};
    for (const g of document.querySelectorAll('#sequence g.msg')) {
      (byConversation[g.dataset.conversation] ||= []).push(g.dataset.performative);
    }
    for (const [id, acts] of Object.entries(byConversation)) {
      if (id.startsWith(p) && acts.join(' ').startsWith('request agree inform')) return id;
    }
    return false;
  }, prefix, { timeout });
  return handle.jsonValue();
}

/// The frame of a dashboard test against `coral ARGS…`: starts it (it must print its dashboard
/// URL), opens the page in a fresh headless Chromium, runs `body(page)`, checks the page raised no
/// error, saves a full-page screenshot, and cleans up whatever happens; a failure prints
/// "FAILED: …" and sets the exit code.
export async function dashboardTest(coral, args, screenshot, deadline, body) {
  const { mkdtempSync, mkdirSync, rmSync } = await import('node:fs');
  const { tmpdir } = await import('node:os');
  const { join, dirname } = await import('node:path');
  const profile = mkdtempSync(join(tmpdir(), 'coral-chromium-'));
  let child, browser;
  try {
    let url;
    [child, url] = await startWithDashboard(coral, args, deadline);
    browser = await launchBrowser(profile);
    const [page, errors] = await openDashboard(browser, url, deadline);
    await body(page);
    if (errors.length) throw new Error('page errors: ' + errors.join('; '));
    mkdirSync(dirname(screenshot), { recursive: true });
    await page.screenshot({ path: screenshot, fullPage: true });
    console.log('screenshot', screenshot);
    console.log('ok');
  } catch (error) {
    console.error('FAILED:', error.message);
    process.exitCode = 1;
  } finally {
    if (browser) await browser.close();
    if (child) child.kill('SIGKILL');
    rmSync(profile, { recursive: true, force: true });
  }
}
