// The dashboard in a real browser: starts `coral web --showcase` on 127.0.0.1 and a free port,
// loads the page in headless Chromium (Debian's /usr/bin/chromium driven by playwright-core),
// and checks that it connects, that the robots move, that the sniffer shows the
// request/agree/inform sequence and that the platform and curve views are filled; saves a
// screenshot. Every wait is for a condition, with a deadline.
//   node web/browser_test.mjs CORAL_BINARY SCREENSHOT.png
import { mkdtempSync, writeFileSync, mkdirSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { launchBrowser, openDashboard, robotPositions, startWithDashboard, waitForMovement, waitForRequestAgreeInform } from './browser_support.mjs';

const [coral, screenshot] = process.argv.slice(2);
if (!coral || !screenshot) { console.error('usage: browser_test.mjs CORAL SCREENSHOT.png'); process.exit(2); }
const DEADLINE = 20000;
let server, browser;
const profile = mkdtempSync(join(tmpdir(), 'coral-web-chromium-'));
const runs = mkdtempSync(join(tmpdir(), 'coral-web-runs-'));

function check(condition, message) { if (!condition) throw new Error(message); }

/// Test data for the curves view: a blocks.csv shaped like a learning curve.
function writeRunFolder(name, scale) {
  const dir = join(runs, name);
  mkdirSync(dir);
  let text = 'block,mean,std,success_rate\n';
  for (let b = 0; b < 30; b++) {
    const mean = -800 * Math.exp(-b / (4 * scale)) + 60;
    text += `${b},${mean},${120 * Math.exp(-b / 10) + 15},${Math.min(1, b / 20)}\n`;
  }
  writeFileSync(join(dir, 'blocks.csv'), text);
  return dir;
}

try {
  let url;
  [server, url] = await startWithDashboard(coral, ['web', '--web', '127.0.0.1:0', '--showcase',
    '--runs', writeRunFolder('cq', 1), '--runs', writeRunFolder('hq', 2)], DEADLINE);
  // A fresh profile directory (playwright passes it to Chromium as --user-data-dir).
  browser = await launchBrowser(profile);
  // It connects: the server-sent events stream is open.
  const [page, errors] = await openDashboard(browser, url, DEADLINE);

  // The robots move: a position differs between two reads.
  await page.waitForFunction(() => document.querySelectorAll('#robots tr[data-robot]').length === 3, null, { timeout: DEADLINE });
  const first = await robotPositions(page);
  await waitForMovement(page, first, 1, DEADLINE);
  const second = await robotPositions(page);
  console.log('robots moved:', JSON.stringify(first), '->', JSON.stringify(second));

  // The sniffer shows request, agree, inform in that order in one conversation.
  const conversation = await waitForRequestAgreeInform(page, '', DEADLINE);
  console.log('sniffer conversation', conversation);

  // Filtering by that conversation leaves exactly its three messages.
  await page.selectOption('#filter-conversation', conversation);
  const acts = await page.$$eval('#sequence g.msg', (gs) => gs.map((g) => g.dataset.performative));
  check(acts.join(' ') === 'request agree inform', 'filtered sniffer shows ' + acts.join(' '));
  // Filtering by a robot agent keeps only messages it sent or received.
  const agentOption = await page.$$eval('#filter-agent option', (os) => os.map((o) => o.value).find((v) => v.startsWith('robot')));
  await page.selectOption('#filter-conversation', '');
  await page.selectOption('#filter-agent', agentOption);
  const lifelines = await page.$$eval('#sequence g.head text', (ts) => ts.map((t) => t.textContent));
  const agent = agentOption.split('@')[0];
  check(lifelines.includes(agent) && lifelines.length >= 2 && !lifelines.some((l) => l.startsWith('robot') && l !== agent),
    'agent filter shows lifelines ' + lifelines);
  await page.selectOption('#filter-agent', '');

  // The platform view: the main container and the robots' container, DF entries with their types.
  await page.waitForFunction(() => document.querySelectorAll('#containers > li').length === 2, null, { timeout: DEADLINE });
  const dfTypes = await page.$$eval('#df tbody tr td:nth-child(3)', (tds) => tds.map((td) => td.textContent));
  check(dfTypes.filter((t) => t === 'robot').length === 3 && dfTypes.includes('broker'), 'DF types ' + dfTypes);
  // The learning curves: one line per run folder (the two given, the showcase's two trainings).
  await page.waitForFunction(() => document.querySelectorAll('#curves polyline.curve').length === 4, null, { timeout: DEADLINE });

  // A bad query parameter, asked by the browser: 400 with a message.
  const bad = await page.evaluate(async () => { const r = await fetch('/api/messages?limit=abc'); return [r.status, await r.text()]; });
  check(bad[0] === 400 && bad[1].includes('"limit"'), 'bad query answered ' + bad);
  check(errors.length === 0, 'page errors: ' + errors.join('; '));

  mkdirSync(dirname(screenshot), { recursive: true });
  await page.screenshot({ path: screenshot, fullPage: true });
  console.log('screenshot', screenshot);

  // The server stops cleanly on SIGTERM, with the page's stream still open.
  const exited = new Promise((resolve) => server.on('exit', (code, signal) => resolve([code, signal])));
  server.kill('SIGTERM');
  const timer = setTimeout(() => { console.error('coral web did not stop on SIGTERM'); process.exit(1); }, DEADLINE);
  const [code] = await exited;
  clearTimeout(timer);
  server = null;
  check(code === 0, 'coral web exited with ' + code);
  console.log('ok');
} catch (error) {
  console.error('FAILED:', error.message);
  process.exitCode = 1;
} finally {
  if (browser) await browser.close();
  if (server) server.kill('SIGKILL');
  rmSync(profile, { recursive: true, force: true });
  rmSync(runs, { recursive: true, force: true });
}
