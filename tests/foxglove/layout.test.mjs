// docs/foxglove/marops-layout.json against a real `marops serve` of the default scenario: every topic the layout names
// is an advertised channel, every message path's field exists in that channel's JSON Schema (an array index within its
// length), and every frame it names (the 3-D panel's followed frame, a layer's frame) is in the published frame tree.
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { SOURCE_DIR, start_marops } from '../common/serve.mjs';
import { collect, foxglove_client } from './client.mjs';

const LAYOUT = path.join(SOURCE_DIR, 'docs', 'foxglove', 'marops-layout.json');

// Every string of the layout that names a topic or a message path ("/topic" or "/topic.field[0].x"), as object keys
// (the 3-D panel's topic settings) or values, with where it is; and the frames (followTf, a layer's frameId).
function names_in(layout) {
  const topics = [], frames = [];
  const walk = (node, where) => {
    if (typeof node === 'string') {
      if (node.startsWith('/')) topics.push({ name: node, where });
    } else if (Array.isArray(node)) {
      node.forEach((v, k) => walk(v, `${where}[${k}]`));
    } else if (node && typeof node === 'object') {
      for (const [key, value] of Object.entries(node)) {
        if (key.startsWith('/')) topics.push({ name: key, where: `${where}.${key}` });
        if ((key === 'followTf' || key === 'frameId') && typeof value === 'string') frames.push({ name: value, where: `${where}.${key}` });
        walk(value, `${where}.${key}`);
      }
    }
  };
  walk(layout, 'layout');
  return { topics, frames };
}

// The schema node a message path's rest (".a.b[2].c") leads to, or a sentence saying where it stops.
function field_of(schema, rest) {
  let node = schema;
  const parts = rest.match(/\.[^.[\]]+|\[\d+\]/g) ?? [];
  if (parts.join('') !== rest) return `cannot read the message path '${rest}'`;
  for (const part of parts) {
    if (part.startsWith('.')) {
      const key = part.slice(1);
      if (node.type !== 'object' || !node.properties || !(key in node.properties)) return `no field '${key}' (at ${part} of ${rest})`;
      node = node.properties[key];
    } else {
      const index = Number(part.slice(1, -1));
      if (node.type !== 'array' || !node.items) return `not an array at ${part} of ${rest}`;
      if (node.maxItems !== undefined && index >= node.maxItems) return `index ${index} beyond the ${node.maxItems} items (at ${part} of ${rest})`;
      node = node.items;
    }
  }
  return node;
}

// The problems of a layout against the advertised channels and the frames of the tree; [] when it fits.
function problems(layout, channels, frames) {
  const out = [];
  const { topics, frames: named_frames } = names_in(layout);
  assert.ok(topics.length > 0, 'the layout names topics');
  for (const { name, where } of topics) {
    // The longest advertised topic that the name starts with, followed by its end or a field path.
    const channel = channels.filter((c) => name === c.topic || name.startsWith(`${c.topic}.`) || name.startsWith(`${c.topic}[`))
      .sort((a, b) => b.topic.length - a.topic.length)[0];
    if (!channel) { out.push(`${where}: '${name}' is no advertised topic`); continue; }
    const rest = name.slice(channel.topic.length);
    if (!rest) continue;
    const node = field_of(JSON.parse(channel.schema), rest);
    if (typeof node === 'string') out.push(`${where}: ${channel.topic}: ${node}`);
    else if (node.type === 'object' || node.type === 'array') out.push(`${where}: ${name} is not a leaf (a ${node.type})`);
  }
  for (const { name, where } of named_frames) {
    if (!frames.has(name)) out.push(`${where}: no frame '${name}' in /tf (have ${[...frames].join(', ')})`);
  }
  return out;
}

let server, fox, frames;
before(async () => {
  server = await start_marops();  // no scenario: the server's default
  fox = await foxglove_client(server.port);
  const got = await collect(fox, ['/tf'], 1);
  const transforms = got.get('/tf')[0].message.transforms;
  frames = new Set(transforms.flatMap((t) => [t.parent_frame_id, t.child_frame_id]));
});
after(async () => {
  if (fox) fox.close();
  if (server) await server.stop();
});

test('every topic, field and frame the layout names is advertised by marops serve', () => {
  const layout = JSON.parse(fs.readFileSync(LAYOUT, 'utf8'));
  const channels = [...fox.channels.values()];
  assert.deepEqual(problems(layout, channels, frames), []);
  // What the layout is for: the 3-D panel follows the vessel; plots of the vessel's motion, the crane tip, the wire.
  const config = layout.configById;
  const three_d = Object.entries(config).find(([id]) => id.startsWith('3D!'))[1];
  assert.equal(three_d.followTf, 'vesselModel');
  const plotted = Object.entries(config).filter(([id]) => id.startsWith('Plot!')).flatMap(([, c]) => c.paths.map((p) => p.value));
  for (const p of ['/marops/vesselModel.cgShipMotion.angularDisplacement.roll', '/marops/vesselModel.cgShipMotion.angularDisplacement.pitch',
    '/marops/vesselModel.cgShipMotion.ned.down', '/marops/crane.tipPosition[2]', '/marops/crane.wireTension']) {
    assert.ok(plotted.includes(p), `${p} plotted`);
  }
  assert.ok(Object.entries(config).some(([id, c]) => id.startsWith('RosOut!') && c.topicToRender === '/log'), 'the log panel shows /log');
  // Every panel of the tree is configured, and every configured panel is in the tree.
  const in_tree = [];
  const leaves = (n) => { if (typeof n === 'string') in_tree.push(n); else { leaves(n.first); leaves(n.second); } };
  leaves(layout.layout);
  assert.deepEqual(in_tree.sort(), Object.keys(config).sort());
});

test('the check fails on a misspelt topic, a misspelt field, an index past the array and an unknown frame', () => {
  const channels = [...fox.channels.values()];
  const layout = JSON.parse(fs.readFileSync(LAYOUT, 'utf8'));
  const wrong = structuredClone(layout);
  const plots = Object.keys(wrong.configById).filter((id) => id.startsWith('Plot!'));
  wrong.configById[plots[0]].paths[0].value = '/marops/vesselModle.cgShipMotion.angularDisplacement.roll';
  wrong.configById[plots[0]].paths[1].value = '/marops/vesselModel.cgShipMotion.angularDisplacement.pich';
  wrong.configById[plots[1]].paths[0].value = '/marops/crane.tipPosition[3]';
  wrong.configById[Object.keys(wrong.configById).find((id) => id.startsWith('3D!'))].followTf = 'vessel';
  const found = problems(wrong, channels, frames);
  assert.equal(found.length, problems(layout, channels, frames).length + 4, found.join('\n'));
  for (const expected of [/'\/marops\/vesselModle\.cgShipMotion\.angularDisplacement\.roll' is no advertised topic/,
    /no field 'pich'/, /index 3 beyond the 3 items/, /no frame 'vessel'/]) {
    assert.ok(found.some((p) => expected.test(p)), `${expected} in\n${found.join('\n')}`);
  }
});
