// The dashboard of the fleet at 32 robots with a robot killed (issue 26), in a real browser
// (headless Chromium): `coral demo --task any --robots 32 --goals 30 --seed 1 --kill robot11@1.5`,
// the make demo scenario, in real time. Checks that every robot is listed, that robot11 is shown
// killed, that the robot that took its goal over is marked (the table's data-took-over, which the
// arena draws with an orange ring around it and its goal), that the arena is sized for the team
// and that the legend says what the marks mean; saves a screenshot. Every wait is for a condition,
// with a deadline.
//   node web/fleet_kill_browser_test.mjs CORAL_BINARY SCREENSHOT.png
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { dashboardTest } from './browser_support.mjs';

const [coral, screenshot] = process.argv.slice(2);
if (!coral || !screenshot) { console.error('usage: fleet_kill_browser_test.mjs CORAL SCREENSHOT.png'); process.exit(2); }
const DEADLINE = 90000;
const out = mkdtempSync(join(tmpdir(), 'coral-fleet-kill-out-'));

function check(condition, message) { if (!condition) throw new Error(message); }

await dashboardTest(coral, ['demo', '--task', 'any', '--robots', '32', '--goals', '30', '--kill', 'robot11@1.5',
  '--web', '127.0.0.1:0', '--speed', '1', '--linger', '120', '--quiet', '--seed', '1', '--out', out], screenshot,
DEADLINE, async (page) => {
  await page.waitForFunction(() => document.querySelectorAll('#robots tr[data-robot]').length === 32, null, { timeout: DEADLINE });
  await page.waitForFunction(() => document.querySelector('#robots tr[data-robot="robot11"]')?.dataset.state === 'KILLED',
    null, { timeout: DEADLINE });
  await page.waitForFunction(() => document.querySelectorAll('#robots tr[data-took-over]').length === 1, null, { timeout: DEADLINE });
  const taker = await page.$eval('#robots tr[data-took-over]', (row) => [row.dataset.robot, row.dataset.goal]);
  check(taker[0] !== 'robot11' && /^goal\d+$/.test(taker[1]), 'took over: ' + taker);
  console.log('robot11 killed;', taker[0], 'took over', taker[1]);
  const size = await page.$eval('#arena', (c) => [c.width, c.height]);
  check(size[0] === 560 && size[1] === 560, 'arena ' + size);
  const legend = await page.$eval('#arena-legend', (l) => l.textContent);
  for (const text of ['killed, where it stopped', 'allocated again', 'its number'])
    check(legend.includes(text), 'legend: ' + legend);
  // The page's colours for a team of 64 are all different.
  const colours = await page.evaluate(() => new Set([...Array(64).keys()].map((i) => robotColour(i, 64))).size);
  check(colours === 64, colours + ' colours for 64 robots');
});
rmSync(out, { recursive: true, force: true });
