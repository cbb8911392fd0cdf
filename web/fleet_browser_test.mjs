// The dashboard of a running `coral demo --task any` (issue 16) in a real browser: the fleet's
// mission in real time (8 robots, 6 goals), the page in headless Chromium (Debian's
// /usr/bin/chromium driven by playwright-core). Checks that every robot is listed, that the six
// robots the broker chose show their goal (the table, and the robot-to-goal lines the arena
// draws from it), that they move, and that the sniffer shows an allocation round — the broker's
// cfp, a robot's propose, the accept-proposal and the robot's inform — in one conversation;
// saves a screenshot. Every wait is for a condition, with a deadline.
//   node web/fleet_browser_test.mjs CORAL_BINARY SCREENSHOT.png
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { dashboardTest, robotPositions, waitForMovement } from './browser_support.mjs';

const [coral, screenshot] = process.argv.slice(2);
if (!coral || !screenshot) { console.error('usage: fleet_browser_test.mjs CORAL SCREENSHOT.png'); process.exit(2); }
const DEADLINE = 60000;
const out = mkdtempSync(join(tmpdir(), 'coral-fleet-out-'));

function check(condition, message) { if (!condition) throw new Error(message); }

await dashboardTest(coral, ['demo', '--task', 'any', '--robots', '8', '--goals', '6', '--web', '127.0.0.1:0',
  '--speed', '0.5', '--linger', '120', '--quiet', '--seed', '3', '--out', out], screenshot, DEADLINE, async (page) => {
  await page.waitForFunction(() => document.querySelectorAll('#robots tr[data-robot]').length === 8, null, { timeout: DEADLINE });
  // Six robots carry a goal, each a different one of goal0 … goal5.
  await page.waitForFunction(() => document.querySelectorAll('#robots tr[data-goal]').length === 6, null, { timeout: DEADLINE });
  const goals = await page.$$eval('#robots tr[data-goal]', (rows) => rows.map((r) => r.dataset.goal));
  check(new Set(goals).size === 6 && goals.every((g) => /^goal[0-5]$/.test(g)), 'allocated goals ' + goals);
  const first = await robotPositions(page);
  await waitForMovement(page, first, 4, DEADLINE);

  // The sniffer: one conversation holding cfp, propose, accept-proposal and inform.
  const handle = await page.waitForFunction(() => {
    const byConversation = {};
    for (const g of document.querySelectorAll('#sequence g.msg'))
      (byConversation[g.dataset.conversation] ||= new Set()).add(g.dataset.performative);
    for (const [id, acts] of Object.entries(byConversation))
      if (['cfp', 'propose', 'accept-proposal', 'inform'].every((a) => acts.has(a))) return id;
    return false;
  }, null, { timeout: DEADLINE });
  const conversation = await handle.jsonValue();
  console.log('allocation round in the sniffer:', conversation);
  await page.selectOption('#filter-conversation', conversation);
  const acts = await page.$$eval('#sequence g.msg', (gs) => gs.map((g) => g.dataset.performative));
  check(acts[0] === 'cfp' && acts.filter((a) => a === 'accept-proposal').length >= 1, 'round shows ' + acts.join(' '));
  await page.selectOption('#filter-conversation', '');
});
rmSync(out, { recursive: true, force: true });
