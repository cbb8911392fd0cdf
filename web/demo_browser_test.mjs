// The dashboard of a running `coral demo` in a real browser: starts the mission (real time, the
// dashboard on 127.0.0.1 and a free port), loads the page in headless Chromium (Debian's
// /usr/bin/chromium driven by playwright-core) and checks that it connects, that the two robots
// move, that the sniffer shows the demo's request/agree/inform sequence between the broker and a
// robot agent, that the platform view lists the robot containers and the DF services and that the
// learning curves of the demo's two trainings are drawn; saves
// a screenshot. Every wait is for a condition, with a deadline.
//   node web/demo_browser_test.mjs CORAL_BINARY SCREENSHOT.png
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { dashboardTest, robotPositions, waitForMovement, waitForRequestAgreeInform } from './browser_support.mjs';

const [coral, screenshot] = process.argv.slice(2);
if (!coral || !screenshot) { console.error('usage: demo_browser_test.mjs CORAL SCREENSHOT.png'); process.exit(2); }
const DEADLINE = 60000;
const out = mkdtempSync(join(tmpdir(), 'coral-demo-out-'));

function check(condition, message) { if (!condition) throw new Error(message); }

await dashboardTest(coral, ['demo', '--web', '127.0.0.1:0', '--speed', '1', '--linger', '120', '--quiet',
  '--episodes', '3000', '--out', out], screenshot, DEADLINE, async (page) => {
  // The two robots of the mission appear and move.
  await page.waitForFunction(() => document.querySelectorAll('#robots tr[data-robot]').length === 2, null, { timeout: DEADLINE });
  const first = await robotPositions(page);
  await waitForMovement(page, first, 4, DEADLINE);
  console.log('robots moved from', JSON.stringify(first), 'to', JSON.stringify(await robotPositions(page)));

  // The sniffer: the broker's fipa-request to a robot agent, its agree and its inform.
  const conversation = await waitForRequestAgreeInform(page, 'broker', DEADLINE);
  console.log('sniffer conversation', conversation);
  await page.selectOption('#filter-conversation', conversation);
  const acts = await page.$$eval('#sequence g.msg', (gs) => gs.map((g) => g.dataset.performative));
  check(acts.join(' ') === 'request agree inform', 'filtered sniffer shows ' + acts.join(' '));
  const lifelines = await page.$$eval('#sequence g.head text', (ts) => ts.map((t) => t.textContent));
  check(lifelines.includes('broker') && lifelines.some((l) => l.startsWith('robot')), 'lifelines ' + lifelines);
  await page.selectOption('#filter-conversation', '');

  // The platform view: the main container and the robots' container, which hosts both robot
  // agents; the DF holds the broker's and the robots' services (SPEC §6.1).
  await page.waitForFunction(() => document.querySelectorAll('#containers > li').length === 2, null, { timeout: DEADLINE });
  const robotsContainer = await page.$$eval('#containers > li', (lis) => lis.map((li) => li.textContent).find((t) => t.includes('robots')) || '');
  check(robotsContainer.includes('robot0') && robotsContainer.includes('robot1'), 'robots container ' + robotsContainer);
  const dfTypes = await page.$$eval('#df tbody tr td:nth-child(3)', (tds) => tds.map((td) => td.textContent));
  check(dfTypes.includes('broker') && dfTypes.filter((t) => t === 'robot').length === 2, 'DF types ' + dfTypes);
  // The learning curves of the two MAAC trainings the demo just ran (its run folders).
  await page.waitForFunction(() => document.querySelectorAll('#curves polyline.curve').length === 2, null, { timeout: DEADLINE });
});
rmSync(out, { recursive: true, force: true });
