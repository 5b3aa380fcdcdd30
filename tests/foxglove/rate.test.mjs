// marops serve --foxglove-rate-hz: the Foxglove channels publish every round(step rate / rate)-th step, so over the
// same simulated second a lower rate yields fewer messages. Counted in simulated time (the message timestamps), never
// by the wall clock. Out of its declared range the option is refused (exit code 2).
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { test } from 'node:test';

import { SOURCE_DIR, marops_bin, start_marops } from '../common/serve.mjs';
import { collect, foxglove_client } from './client.mjs';

const SECOND_NS = 1000000000n;

// The timestamps (ns of simulation time) of `count` consecutive /marops/crane messages from a server at `rate_hz`
// (undefined: the default).
async function timestamps(rate_hz, count) {
  const server = await start_marops({ scenario: 'scenarios/gunnerus_crane.json',
    extra_args: rate_hz === undefined ? [] : ['--foxglove-rate-hz', String(rate_hz)] });
  try {
    const fox = await foxglove_client(server.port);
    try {
      const got = await collect(fox, ['/marops/crane'], count, 60000);
      return got.get('/marops/crane').map((m) => m.timestamp);
    } finally { fox.close(); }
  } finally { await server.stop(); }
}

// How many of the timestamps fall in the simulated second that starts at the first.
const in_first_second = (ts) => ts.filter((t) => t - ts[0] < SECOND_NS).length;

test('a lower publication rate yields fewer messages over the same simulated second', async () => {
  // The Gunnerus scenarios step at 100 Hz: 50 Hz (the default) is every 2nd step, 10 Hz every 10th.
  const fast = await timestamps(undefined, 60);
  const slow = await timestamps(10, 12);
  const per_second = { fast: in_first_second(fast), slow: in_first_second(slow) };
  console.log(`messages in one simulated second: ${JSON.stringify(per_second)}`);
  // At most one message per period; a client whose send buffer is full may miss one (droppable message data).
  assert.ok(per_second.fast <= 50 && per_second.fast >= 45, `50 Hz: ${per_second.fast} in a simulated second`);
  assert.ok(per_second.slow <= 10 && per_second.slow >= 9, `10 Hz: ${per_second.slow} in a simulated second`);
  // Consecutive messages are whole publication periods apart (a multiple: a full send buffer may drop one).
  for (const [ts, period] of [[fast, 20000000n], [slow, 100000000n]]) {
    for (let k = 1; k < ts.length; ++k) {
      const gap = ts[k] - ts[k - 1];
      assert.ok(gap > 0n && gap % period === 0n, `gap ${gap} ns is a multiple of ${period} ns`);
    }
  }
});

test('--foxglove-rate-hz outside its declared range is refused with exit code 2', () => {
  for (const rate of ['0', '0.01', '5000', 'fast']) {
    const r = spawnSync(marops_bin(), ['serve', '--foxglove-rate-hz', rate, '--port', '0'], { cwd: SOURCE_DIR, encoding: 'utf8', timeout: 30000 });
    assert.equal(r.status, 2, `--foxglove-rate-hz ${rate}: exit ${r.status}\n${r.stderr}`);
    assert.match(r.stderr, /foxglove-rate-hz/);
  }
  const help = spawnSync(marops_bin(), ['serve', '--help'], { cwd: SOURCE_DIR, encoding: 'utf8' });
  assert.match(help.stdout, /--foxglove-rate-hz/);
  assert.match(help.stdout, /--foxglove-rate-hz FLOAT:FLOAT in \[0\.1 - 1000\]=50\n/);
});
