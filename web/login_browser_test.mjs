// The dashboard behind a login, over HTTPS, in a real browser (issue 33, part 4): starts
// `coral web --showcase` with a self-signed certificate (made here with openssl) and a token
// file; in headless Chromium the page is the login form and nothing else — the API and the
// event stream answer 401 to the page's own fetches; the token logs in and the arena goes live
// with the robots moving, and its log-out button leads back to the login page; a second browser
// with a wrong token is told so, and its next try at once (even with the right token) is
// refused as too many failed logins. Every wait is for a condition, with a deadline.
//   node web/login_browser_test.mjs CORAL_BINARY SCREENSHOT.png
import { execFileSync } from 'node:child_process';
import { chmodSync, mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { launchBrowser, robotPositions, startWithDashboard, waitForMovement } from './browser_support.mjs';

const [coral, screenshot] = process.argv.slice(2);
if (!coral || !screenshot) { console.error('usage: login_browser_test.mjs CORAL SCREENSHOT.png'); process.exit(2); }
const DEADLINE = 20000;
const TOKEN = 'c0ra1-7e5t-' + process.pid;
let server, browser, stranger;
const work = mkdtempSync(join(tmpdir(), 'coral-web-login-'));

function check(condition, message) { if (!condition) throw new Error(message); }

/// Submits `token` on the login page; resolves with the answer's status once it has loaded.
async function logIn(page, url, token) {
  await page.goto(url);
  await page.waitForSelector('#login', { timeout: DEADLINE });
  await page.fill('#token', token);
  const answer = page.waitForResponse((r) => r.url().endsWith('/login') && r.request().method() === 'POST', { timeout: DEADLINE });
  await page.click('#login button');
  const status = (await answer).status();
  await page.waitForLoadState('load', { timeout: DEADLINE });
  return status;
}

try {
  const crt = join(work, 'web.crt'), key = join(work, 'web.key'), tokenFile = join(work, 'token');
  execFileSync('openssl', ['req', '-x509', '-newkey', 'ec', '-pkeyopt', 'ec_paramgen_curve:prime256v1',
    '-nodes', '-days', '1', '-subj', '/CN=127.0.0.1', '-addext', 'subjectAltName=IP:127.0.0.1',
    '-keyout', key, '-out', crt], { stdio: 'ignore' });
  writeFileSync(tokenFile, TOKEN + '\n');
  chmodSync(tokenFile, 0o600);
  let url;
  [server, url] = await startWithDashboard(coral, ['web', '--web', '127.0.0.1:0', '--showcase',
    '--robots', '2', '--tls-cert', crt, '--tls-key', key, '--web-token', tokenFile], DEADLINE);
  check(url.startsWith('https://'), 'the dashboard is at ' + url);
  browser = await launchBrowser(join(work, 'profile'), { ignoreHTTPSErrors: true });
  const page = browser.pages()[0] || await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));

  // Without the token: the login page, and nothing of the dashboard.
  await page.goto(url);
  await page.waitForSelector('#login', { timeout: DEADLINE });
  check(await page.$('#arena') === null && await page.$('#status') === null, 'the login page shows the dashboard');
  const closed = await page.evaluate(async () => Promise.all(
    ['/api/messages', '/api/arena', '/api/platform', '/events', '/dashboard.js'].map(async (p) => [p, (await fetch(p)).status])));
  check(closed.every(([, status]) => status === 401), 'without a session: ' + JSON.stringify(closed));

  // The token: the dashboard, live, its robots moving.
  check(await logIn(page, url, TOKEN) === 303, 'the token was not taken');
  await page.waitForSelector('#status.live', { timeout: DEADLINE });
  await page.waitForFunction(() => document.querySelectorAll('#robots tr[data-robot]').length === 2, null, { timeout: DEADLINE });
  const first = await robotPositions(page);
  await waitForMovement(page, first, 1, DEADLINE);
  const open = await page.evaluate(async () => (await fetch('/api/messages')).status);
  check(open === 200, 'with a session /api/messages answered ' + open);
  console.log('logged in; robots moved from', JSON.stringify(first));
  check(await page.isVisible('#logout button'), 'no log-out button behind the login');
  mkdirSync(dirname(screenshot), { recursive: true });
  await page.screenshot({ path: screenshot, fullPage: true });
  // Logging out: the login page again, and the API closed to this browser.
  await Promise.all([page.waitForNavigation({ timeout: DEADLINE }), page.click('#logout button')]);
  await page.waitForSelector('#login', { timeout: DEADLINE });
  const after = await page.evaluate(async () => (await fetch('/api/messages')).status);
  check(after === 401, 'after logging out /api/messages answered ' + after);

  // Another browser with a wrong token: told so; trying again at once is refused.
  stranger = await launchBrowser(join(work, 'stranger'), { ignoreHTTPSErrors: true });
  const guess = stranger.pages()[0] || await stranger.newPage();
  check(await logIn(guess, url, 'not-the-token') === 401, 'a wrong token was not answered 401');
  await guess.waitForSelector('#login-error', { timeout: DEADLINE });
  check((await guess.textContent('#login-error')).includes('That is not the token'), 'a wrong token was not refused');
  // At once (the address waits a second after its first failure): the right token, refused unread.
  const [status, said] = await guess.evaluate(async (token) => {
    const r = await fetch('/login', { method: 'POST', body: new URLSearchParams({ token }) });
    return [r.status, await r.text()];
  }, TOKEN);
  check(status === 429 && said.includes('Too many failed logins'), 'a second try at once was answered ' + status);
  check(await guess.$('#status') === null, 'the throttled browser sees the dashboard');
  check(errors.length === 0, 'page errors: ' + errors.join('; '));
  console.log('ok');
} catch (error) {
  console.error('FAILED:', error.message);
  process.exitCode = 1;
} finally {
  if (stranger) await stranger.close();
  if (browser) await browser.close();
  if (server) server.kill('SIGKILL');
  rmSync(work, { recursive: true, force: true });
}
