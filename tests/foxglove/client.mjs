// The Foxglove side of the tests: a @foxglove/ws-protocol client connected to a real `marops serve`, with what the
// server announced (serverInfo, channels, services) and the status messages it sent.
import assert from 'node:assert/strict';

import WebSocket from 'ws';
import ws_protocol from '@foxglove/ws-protocol';

const { FoxgloveClient } = ws_protocol;

// A connected client with its serverInfo and advertised channels; `query` is the URL's ("?token=..").
export async function foxglove_client(port, query = '') {
  const ws = new WebSocket(`ws://127.0.0.1:${port}/${query}`, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const channels = new Map();
  const statuses = [];
  const services = new Map();
  client.on('status', (s) => statuses.push(s));
  client.on('advertiseServices', (list) => { for (const s of list) services.set(s.name, s); });
  const info = new Promise((resolve, reject) => {
    client.on('serverInfo', resolve);
    client.on('error', reject);
  });
  const advertised = new Promise((resolve) => {
    client.on('advertise', (list) => { for (const c of list) channels.set(c.id, c); resolve(); });
  });
  const server_info = await info;
  await advertised;
  return { client, ws, channels, services, statuses, server_info, close: () => client.close() };
}

export function by_topic(channels, topic) {
  const c = [...channels.values()].find((ch) => ch.topic === topic);
  assert.ok(c, `channel ${topic} advertised (have ${[...channels.values()].map((ch) => ch.topic).join(', ')})`);
  return c;
}

// Subscribes to the given topics and collects their messages ({timestamp, message}) until each has `count`.
export function collect(fox, topics, count, timeout_ms = 20000) {
  const wanted = new Map();
  const got = new Map();
  for (const t of topics) {
    const ch = by_topic(fox.channels, t);
    wanted.set(fox.client.subscribe(ch.id), t);
    got.set(t, []);
  }
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`timed out waiting for ${topics.join(', ')}`)), timeout_ms);
    fox.client.on('message', ({ subscriptionId, timestamp, data }) => {
      const topic = wanted.get(subscriptionId);
      if (!topic) return;
      const text = new TextDecoder().decode(data);
      got.get(topic).push({ timestamp, message: JSON.parse(text) });
      if ([...got.values()].every((list) => list.length >= count)) {
        clearTimeout(timer);
        for (const id of wanted.keys()) fox.client.unsubscribe(id);
        resolve(got);
      }
    });
  });
}
