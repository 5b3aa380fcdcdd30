// The 3-D view: the vessel's hull (the scenario's, served as /hull.json, else a Gunnerus-sized box), the knuckle-boom
// crane posed from telemetry, the wire and payload, the DP set-point and the animated sea, in a NED world (x north,
// y east, z down) mapped into three.js's y-up frame. Creates nothing and logs nothing when the browser has no WebGL: the
// caller shows a notice instead.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { SeaSurface } from './sea.js';
import { joints_from_state } from './crane_kinematics.js';

// Gunnerus after the 2019 lengthening (physics.md): 36.25 m overall, 33.9 m between perpendiculars, beam 9.6 m,
// draught 2.786 m; centre of gravity 1.39 m aft of midship, KG about 2.79 m. The body origin is the CG.
export const HULL = { loa_m: 36.25, lpp_m: 33.9, beam_m: 9.6, draught_m: 2.786, depth_m: 4.6, kg_m: 2.79, cg_from_ap_m: 33.9 / 2 - 1.39 };

export function webgl_available() {
  try {
    const canvas = document.createElement('canvas');
    return !!(window.WebGLRenderingContext && (canvas.getContext('webgl2') || canvas.getContext('webgl')));
  } catch (e) {
    return false;
  }
}

// Body coordinates (x forward, y starboard, z down, origin at the CG) of a point given from the aft perpendicular,
// to starboard and above the baseline.
function body(from_ap, starboard, above_base) {
  return new THREE.Vector3(from_ap - HULL.cg_from_ap_m, starboard, HULL.kg_m - above_base);
}

// Half breadth (m) of the hull at a station (m from AP) and height above the baseline: a raked stem forward of 24 m, a
// rounded bilge, a keel that rises towards the transom.
function half_breadth(x, z) {
  const half = HULL.beam_m / 2;
  const bilge = Math.min(1, Math.sqrt(Math.max(0, z) / 1.1) * 0.35 + 0.65 * Math.min(1, Math.max(0, z) / 1.1));
  let taper = 1;
  const stem_at = 33.2 + (35.25 - 33.2) * Math.min(1, z / HULL.depth_m); // stem rakes forward with height
  if (x > 22) taper = Math.max(0, Math.sqrt(Math.max(0, 1 - ((x - 22) / (stem_at - 22)) ** 2)));
  if (x < 2) taper *= 0.92 + 0.08 * Math.max(0, (x + 1) / 3);
  return half * taper * bilge;
}

function keel_height(x) { return x < 6 ? 1.4 * ((6 - x) / 7) ** 1.5 : 0; }

function hull_geometry() {
  const stations = [];
  for (let x = -1; x <= 35.25 + 1e-9; x += 0.75) stations.push(x);
  const levels = 10;
  const positions = [];
  const ring = 2 * levels + 1; // port deck edge ... keel ... starboard deck edge
  for (const x of stations) {
    const z0 = keel_height(x);
    for (let k = 0; k < ring; ++k) {
      const side = k < levels ? -1 : 1;
      const j = k < levels ? levels - k : k - levels; // 0 at the keel, levels at the deck
      const z = z0 + ((HULL.depth_m - z0) * j) / levels;
      const y = k === levels ? 0 : side * half_breadth(x, z);
      const p = body(x, y, z);
      positions.push(p.x, p.y, p.z);
    }
  }
  const index = [];
  for (let s = 0; s + 1 < stations.length; ++s) {
    for (let k = 0; k + 1 < ring; ++k) {
      const a = s * ring + k, b = a + 1, c = a + ring, d = c + 1;
      index.push(a, c, b, b, c, d);
    }
  }
  // Transom: a fan from the keel point of the first station.
  for (let k = 0; k + 1 < ring; ++k) index.push(levels, k, k + 1);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  geometry.setIndex(index);
  geometry.computeVertexNormals();
  return geometry;
}

function deck_geometry() {
  const shape = new THREE.Shape();
  const pts = [];
  for (let x = -1; x <= 35.25 + 1e-9; x += 0.75) pts.push([x, half_breadth(x, HULL.depth_m)]);
  shape.moveTo(pts[0][0], -pts[0][1]);
  for (const [x, y] of pts) shape.lineTo(x, -y);
  for (let i = pts.length - 1; i >= 0; --i) shape.lineTo(pts[i][0], pts[i][1]);
  const geometry = new THREE.ShapeGeometry(shape);
  // Shape lies in x-y at z = 0: move it to the deck height in body coordinates.
  geometry.translate(-HULL.cg_from_ap_m, 0, HULL.kg_m - HULL.depth_m);
  return geometry;
}

function box(size, colour, at) {
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(size[0], size[1], size[2]), new THREE.MeshLambertMaterial({ color: colour }));
  if (at) mesh.position.copy(at);
  return mesh;
}

// A box from local origin along +x (length l, section w x h), for the booms.
function beam_x(l, w, h, colour, x0 = 0) {
  const m = box([l, w, h], colour);
  m.position.set(x0 + l / 2, 0, 0);
  return m;
}
function beam_negz(l, w, colour, z0 = 0, x = 0) {
  const m = box([w, w, l], colour);
  m.position.set(x, 0, z0 - l / 2);
  return m;
}

// The served hull (GET /hull.json, docs/protocol.md): vertices already in body axes, triangles wound outward. The
// triangles below the design waterline (z down: every corner at or below waterline_z_m) take the antifouling red, so
// the waterline shows as a colour edge against the sea; the decks (facing up, -z) grey, the rest the topside blue.
function served_hull_mesh(hull) {
  const v = hull.vertices, t = hull.triangles, wl = hull.waterline_z_m;
  const parts = [[], [], []]; // wet, topside, deck
  const p = (i) => new THREE.Vector3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  for (let k = 0; k < t.length; k += 3) {
    const a = t[k], b = t[k + 1], c = t[k + 2];
    const below = v[3 * a + 2] >= wl && v[3 * b + 2] >= wl && v[3 * c + 2] >= wl;
    const n = p(b).sub(p(a)).cross(p(c).sub(p(a))).normalize();
    parts[below ? 0 : n.z < -0.9 ? 2 : 1].push(a, b, c);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(v, 3));
  geometry.setIndex(parts.flat());
  let start = 0;
  parts.forEach((part, material) => { geometry.addGroup(start, part.length, material); start += part.length; });
  geometry.computeVertexNormals();
  const colours = [0x9c2f22, 0x1d3f8f, 0x8a8f96];
  const mesh = new THREE.Mesh(geometry, colours.map((color) => new THREE.MeshLambertMaterial({ color })));
  mesh.name = 'served-hull';
  return mesh;
}

function build_vessel() {
  const vessel = new THREE.Group();
  // The drawn box (a generic Gunnerus-sized hull and deck) until the scenario serves its hull.
  const box_hull = new THREE.Group();
  box_hull.name = 'box-hull';
  box_hull.add(new THREE.Mesh(hull_geometry(), new THREE.MeshLambertMaterial({ color: 0x1d3f8f, side: THREE.DoubleSide })));
  box_hull.add(new THREE.Mesh(deck_geometry(), new THREE.MeshLambertMaterial({ color: 0x8a8f96, side: THREE.DoubleSide })));
  vessel.add(box_hull);
  const white = 0xeef1f4;
  // Deckhouse and bridge forward, funnel, A-frame over the stern.
  const deck_z = HULL.depth_m;
  vessel.add(box([15, 8.2, 2.6], white, body(24.5, 0, deck_z + 1.3)));
  vessel.add(box([8.5, 7.4, 2.4], white, body(26.5, 0, deck_z + 3.8)));
  vessel.add(box([6.0, 8.8, 0.3], 0x2b2f36, body(26.5, 0, deck_z + 5.1)));
  vessel.add(box([1.6, 1.4, 3.0], 0xd8d8d8, body(21.0, 0, deck_z + 4.1)));
  vessel.add(box([0.25, 0.25, 4.5], 0xcccccc, body(28.5, 0, deck_z + 7.5)));
  const aframe = 0xf28c28;
  vessel.add(box([0.4, 0.4, 5.5], aframe, body(-0.2, -3.8, deck_z + 2.75)));
  vessel.add(box([0.4, 0.4, 5.5], aframe, body(-0.2, 3.8, deck_z + 2.75)));
  vessel.add(box([0.4, 8.0, 0.4], aframe, body(-0.2, 0, deck_z + 5.5)));
  return vessel;
}

// Crane in its own frame (x along slew zero, y to port, z up), mounted on the vessel with a half-turn about x so that
// it sits in body axes (y starboard, z down).
function build_crane(geometry, mount_at) {
  const g = geometry;
  const orange = 0xd9401e, grey = 0x3a3f45;
  const mount = new THREE.Group();
  mount.position.copy(body(mount_at.from_ap_m, mount_at.starboard_m, mount_at.above_base_m));
  mount.rotation.x = Math.PI;
  // Pedestal down to the deck, then the column (l0 + l1) up to the main boom pivot.
  const pedestal_h = Math.max(0.3, mount_at.above_base_m - HULL.depth_m);
  const pedestal = new THREE.Mesh(new THREE.CylinderGeometry(0.45, 0.55, pedestal_h, 16), new THREE.MeshLambertMaterial({ color: grey }));
  pedestal.rotation.x = Math.PI / 2;
  pedestal.position.z = -pedestal_h / 2;
  mount.add(pedestal);
  const slew = new THREE.Group();
  mount.add(slew);
  const column_h = g.l0 + g.l1;
  const column = new THREE.Mesh(new THREE.CylinderGeometry(0.35, 0.4, column_h, 16), new THREE.MeshLambertMaterial({ color: orange }));
  column.rotation.x = Math.PI / 2;
  column.position.z = column_h / 2;
  slew.add(column);
  const main = new THREE.Group();
  main.position.set(-g.a, -g.b, column_h);
  slew.add(main);
  main.add(beam_x(g.l2, 0.45, 0.55, orange));
  const outer = new THREE.Group();
  outer.position.set(g.l2, 0, 0);
  main.add(outer);
  outer.add(beam_x(Math.abs(g.c), 0.4, 0.4, orange, Math.min(0, g.c)));
  outer.add(beam_negz(g.l3, 0.42, orange, 0, g.c));
  const telescope = beam_negz(1, 0.3, 0xf0a020, 0, g.c);
  outer.add(telescope);
  const tip = new THREE.Object3D();
  outer.add(tip);
  return { mount, slew, main, outer, telescope, tip, geometry: g };
}

export class Scene3D {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x9cc3dc);
    this.scene.add(new THREE.HemisphereLight(0xdfefff, 0x1c2a36, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(60, 120, 40);
    this.scene.add(sun);

    // NED -> three: three.x = east, three.y = up (-down), three.z = south (-north).
    this.ned = new THREE.Group();
    this.ned.matrixAutoUpdate = false;
    this.ned.matrix.set(0, 1, 0, 0, 0, 0, -1, 0, -1, 0, 0, 0, 0, 0, 0, 1);
    this.scene.add(this.ned);
    this.ned.updateMatrixWorld(true);

    this.sea = new SeaSurface(700, 160);
    this.ned.add(this.sea.mesh);

    this.vessel = build_vessel();
    this.vessel.rotation.order = 'ZYX';
    this.ned.add(this.vessel);
    this.crane = null;
    this.crane_geometry = null;  // from the catalogue: set_crane_geometry
    this.crane_mount = null;

    this.wire = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]),
      new THREE.LineBasicMaterial({ color: 0x111111 }));
    this.wire.frustumCulled = false;
    this.ned.add(this.wire);
    this.payload = box([1.0, 1.0, 0.8], 0xffd21f);
    this.ned.add(this.payload);
    this.wire.visible = this.payload.visible = false;

    const marker_geometry = new THREE.RingGeometry(1.6, 2.2, 32);
    this.setpoint_marker = new THREE.Mesh(marker_geometry, new THREE.MeshBasicMaterial({ color: 0xff3df5, side: THREE.DoubleSide }));
    this.setpoint_marker.visible = false;
    this.ned.add(this.setpoint_marker);
    this.heading_marker = box([6, 0.3, 0.1], 0xff3df5);
    this.setpoint_marker.add(this.heading_marker);
    this.heading_marker.position.set(3, 0, 0);

    this.camera = new THREE.PerspectiveCamera(45, 1, 0.5, 3000);
    this.camera.position.set(38, 26, 48);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = true;
    this.controls.maxPolarAngle = Math.PI * 0.495;
    this.controls.target.set(0, 2, 0);
    this.camera_mode = 'follow';
    this.last_target = null;
    this.resize();
    this.resize_observer = new ResizeObserver(() => this.resize());
    this.resize_observer.observe(container);
  }

  // hull: the "hull" object of GET /hull.json (body axes, metres), or null: the scenario declares none and the box is
  // drawn. The vessel group is posed by the vessel motion either way.
  set_hull(hull) {
    const old = this.vessel.getObjectByName('served-hull');
    if (old) { this.vessel.remove(old); old.geometry.dispose(); old.material.forEach((m) => m.dispose()); }
    if (hull) this.vessel.add(served_hull_mesh(hull));
    this.vessel.getObjectByName('box-hull').visible = !hull;
  }

  // What the view draws as the hull (for the tests): the served mesh's vertex and triangle counts, or the box.
  hull_drawn() {
    const m = this.vessel.getObjectByName('served-hull');
    if (!m) return { served: false, box_visible: this.vessel.getObjectByName('box-hull').visible };
    return { served: true, box_visible: this.vessel.getObjectByName('box-hull').visible, visible: m.visible && this.vessel.visible,
      vertices: m.geometry.attributes.position.count, triangles: m.geometry.index.count / 3,
      normals: m.geometry.attributes.normal ? m.geometry.attributes.normal.count : 0 };
  }

  // geometry: {a, b, c, l0..l3} (m) of the crane model; mount: {from_ap_m, starboard_m, above_base_m}; both complete, or
  // null when the scenario does not give them (then no crane is drawn).
  set_crane_geometry(geometry, mount) {
    this.crane_geometry = geometry;
    this.crane_mount = mount;
    if (this.crane) { this.vessel.remove(this.crane.mount); this.crane = null; }
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = `${w}px`;
    this.renderer.domElement.style.height = `${h}px`;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  // pose: {vessel: {north, east, down, roll, pitch, yaw} | null,
  //        crane: {theta1, theta2, theta3, d4} (joints) or {theta1, cl1, cl2, cl3} (actuators) | null,
  //        wire_ned: {dn, de, dd} (load minus tip) | null, setpoint: {north, east, yaw} | null,
  //        sea: {hs, tp, from_rad}, t}
  update(pose) {
    const v = pose.vessel;
    this.vessel.visible = !!v;
    if (v) {
      this.vessel.position.set(v.north, v.east, v.down);
      this.vessel.rotation.set(v.roll, v.pitch, v.yaw, 'ZYX');
    }
    if (pose.crane && v && this.crane_geometry && this.crane_mount) {
      if (!this.crane) { this.crane = build_crane(this.crane_geometry, this.crane_mount); this.vessel.add(this.crane.mount); }
      const k = pose.crane;
      const q = k.theta2 !== undefined ? k : joints_from_state(k.theta1, k.cl1, k.cl2, k.cl3);
      const c = this.crane;
      c.slew.rotation.z = q.theta1;
      c.main.rotation.y = -q.theta2;
      c.outer.rotation.y = -q.theta3;
      const g = c.geometry;
      const tele_len = Math.max(0.2, q.d4 + 0.3 * g.l3);
      c.telescope.scale.set(1, 1, tele_len);
      c.telescope.position.set(g.c, 0, -(g.l3 + q.d4) + tele_len / 2);
      c.tip.position.set(g.c, 0, -(g.l3 + q.d4));
    }
    if (this.crane) this.crane.mount.visible = !!pose.crane;
    // Wire and payload: from the drawn tip along the crane model's own tip-to-load vector.
    if (this.crane && pose.crane && pose.wire_ned && v) {
      this.vessel.updateMatrixWorld(true);
      const tip_world = this.crane.tip.getWorldPosition(new THREE.Vector3());
      const tip_ned = this.ned.worldToLocal(tip_world);
      const w = pose.wire_ned;
      const load = new THREE.Vector3(tip_ned.x + w.dn, tip_ned.y + w.de, tip_ned.z + w.dd);
      this.wire.geometry.setFromPoints([tip_ned, load]);
      this.payload.position.copy(load);
      this.payload.position.z += 0.4;
      this.wire.visible = this.payload.visible = true;
      this.load_ned = load;
    } else {
      this.wire.visible = this.payload.visible = false;
      this.load_ned = null;
    }
    const sp = pose.setpoint;
    this.setpoint_marker.visible = !!sp;
    if (sp) {
      this.setpoint_marker.position.set(sp.north, sp.east, -0.3);
      this.setpoint_marker.rotation.set(0, 0, sp.yaw || 0);
    }
    const sea = pose.sea || {};
    this.sea.set_sea_state(sea.hs || 0, sea.tp || 10, sea.from_rad || 0);
    const centre = v || { north: 0, east: 0 };
    this.follow(v);
    this.controls.update();
    const camera_ned = this.ned.worldToLocal(this.camera.position.clone());
    this.sea.update(pose.t || 0, centre.north, centre.east, camera_ned);
    this.renderer.render(this.scene, this.camera);
  }

  follow(v) {
    if (this.camera_mode === 'orbit') { this.last_target = null; return; }
    let target_ned;
    if (this.camera_mode === 'crane' && this.load_ned) target_ned = this.load_ned.clone();
    else if (v) target_ned = new THREE.Vector3(v.north, v.east, v.down - 2);
    else target_ned = new THREE.Vector3(0, 0, 0);
    const target = target_ned.applyMatrix4(this.ned.matrix);
    if (this.last_target) {
      const delta = target.clone().sub(this.last_target);
      this.camera.position.add(delta);
    }
    this.controls.target.copy(target);
    this.last_target = target;
  }

  set_camera_mode(mode) { this.camera_mode = mode; this.last_target = null; }
}
