// The animated sea surface: a few JONSWAP components (from the scenario's Hs, Tp and wave direction) summed in the
// vertex shader on a grid in the north-east plane, phase-locked to simulation time. It shows the sea state the
// vessel model is given; it is not the model's own random realisation (the protocol does not advertise its phases).
import * as THREE from 'three';

export const SEA_COMPONENTS = 24; // 8 frequencies x 3 directions
const N_FREQ = 8;
const DIRECTIONS_DEG = [-30, 0, 30];
const G = 9.81;

// JONSWAP (DNV form, gamma 3.3) spectral density in m^2 s / rad.
export function jonswap(w, hs, tp, gamma = 3.3) {
  const wp = (2 * Math.PI) / tp;
  const sigma = w <= wp ? 0.07 : 0.09;
  const pm = (5 / 16) * hs * hs * wp ** 4 * w ** -5 * Math.exp(-1.25 * (wp / w) ** 4);
  return (1 - 0.287 * Math.log(gamma)) * pm * gamma ** Math.exp(-((w - wp) ** 2) / (2 * sigma * sigma * wp * wp));
}

// Components {amplitude_m, omega_rad_s, k_rad_m, propagation_rad, phase_rad} for Hs, Tp and a direction the waves
// come from (rad, clockwise from north). Frequencies span 0.7..2.6 wp (8 bins); directions spread cos^2 over +/-30 deg. The
// amplitudes are scaled so that the sum of A^2/2 equals Hs^2/16 (the variance of the sea state).
export function sea_components(hs, tp, from_rad) {
  const out = [];
  if (!(hs > 0) || !(tp > 0)) return out;
  const wp = (2 * Math.PI) / tp;
  const w0 = 0.7 * wp, w1 = 2.6 * wp, dw = (w1 - w0) / N_FREQ;
  const weights = DIRECTIONS_DEG.map((d) => Math.cos((d * Math.PI) / 180) ** 2);
  const weight_sum = weights.reduce((a, b) => a + b, 0);
  let seed = 12345;
  const random = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
  let variance = 0;
  const n_dir = DIRECTIONS_DEG.length;
  for (let i = 0; i < N_FREQ; ++i) {
    for (let j = 0; j < n_dir; ++j) {
      // Each direction takes its own frequency at random inside its third of the bin: no two components share a
      // frequency, so the pattern does not repeat and a point's time-averaged variance is the spectrum's.
      const w = w0 + (i + (j + random()) / n_dir) * dw;
      const s = jonswap(w, hs, tp);
      const a = Math.sqrt((2 * s * dw * weights[j]) / weight_sum);
      variance += (a * a) / 2;
      out.push({
        amplitude_m: a, omega_rad_s: w, k_rad_m: (w * w) / G,
        propagation_rad: from_rad + Math.PI + (DIRECTIONS_DEG[j] * Math.PI) / 180,
        phase_rad: 2 * Math.PI * random(),
      });
    }
  }
  const scale = variance > 0 ? Math.sqrt((hs * hs) / 16 / variance) : 0;
  for (const c of out) c.amplitude_m *= scale;
  return out;
}

// Elevation (m, up positive) of the components at north/east (m) and time t (s), the same sum as the shader.
export function elevation(components, north, east, t) {
  let eta = 0;
  for (const c of components) {
    const x = north * Math.cos(c.propagation_rad) + east * Math.sin(c.propagation_rad);
    eta += c.amplitude_m * Math.cos(c.omega_rad_s * t - c.k_rad_m * x + c.phase_rad);
  }
  return eta;
}

const vertex_shader = `
  #define N ${SEA_COMPONENTS}
  uniform float time_s;
  uniform vec2 offset_ne;
  uniform vec4 wave[N];      // amplitude, omega, k, phase
  uniform vec2 direction[N]; // cos, sin of the propagation direction
  varying vec3 v_normal_ned;
  varying vec3 v_to_camera_ned;
  varying float v_eta;
  varying float v_dist;
  uniform vec3 camera_ned;
  void main() {
    vec2 ne = position.xy + offset_ne;
    float eta = 0.0;
    vec2 grad = vec2(0.0);
    for (int i = 0; i < N; ++i) {
      float x = dot(ne, direction[i]);
      float arg = wave[i].y * time_s - wave[i].z * x + wave[i].w;
      eta += wave[i].x * cos(arg);
      grad += wave[i].x * wave[i].z * sin(arg) * direction[i];
    }
    // NED: z is down, so the surface sits at z = -eta; the upward normal is (-d eta/dn, -d eta/de, 1) flipped to NED.
    v_normal_ned = normalize(vec3(-grad.x, -grad.y, -1.0));
    v_eta = eta;
    v_to_camera_ned = camera_ned - vec3(ne, -eta);
    vec4 world = modelMatrix * vec4(position.xy, -eta, 1.0);
    v_dist = length(world.xyz - cameraPosition);
    gl_Position = projectionMatrix * viewMatrix * world;
  }
`;

const fragment_shader = `
  uniform vec3 deep_colour;
  uniform vec3 crest_colour;
  uniform vec3 sky_colour;
  uniform float hs;
  varying vec3 v_normal_ned;
  varying vec3 v_to_camera_ned;
  varying float v_eta;
  varying float v_dist;
  void main() {
    vec3 sun_ned = normalize(vec3(0.4, 0.3, -0.85));
    vec3 n = normalize(v_normal_ned);
    vec3 v = normalize(v_to_camera_ned);
    float diffuse = clamp(dot(n, sun_ned), 0.0, 1.0);
    float crest = clamp(v_eta / max(hs, 0.2) + 0.5, 0.0, 1.0);
    vec3 water = mix(deep_colour, crest_colour, crest * 0.6) * (0.6 + 0.5 * diffuse);
    // Schlick's Fresnel term: the sky shows in the water at grazing angles.
    float fresnel = 0.02 + 0.98 * pow(1.0 - clamp(dot(n, v), 0.0, 1.0), 5.0);
    vec3 colour = mix(water, sky_colour * 0.9, fresnel * 0.8);
    float fade = clamp((v_dist - 150.0) / 450.0, 0.0, 1.0);
    gl_FragColor = vec4(mix(colour, sky_colour, fade), 1.0);
  }
`;

export class SeaSurface {
  // size_m: side of the square grid, segments: grid cells per side. The mesh lives in a NED parent (z down).
  constructor(size_m = 600, segments = 200) {
    this.spacing_m = size_m / segments;
    const geometry = new THREE.PlaneGeometry(size_m, size_m, segments, segments);
    const wave = [], direction = [];
    for (let i = 0; i < SEA_COMPONENTS; ++i) { wave.push(new THREE.Vector4()); direction.push(new THREE.Vector2(1, 0)); }
    this.uniforms = {
      time_s: { value: 0 },
      offset_ne: { value: new THREE.Vector2() },
      wave: { value: wave },
      direction: { value: direction },
      deep_colour: { value: new THREE.Color(0x0b3a5c) },
      crest_colour: { value: new THREE.Color(0x5fa8c8) },
      sky_colour: { value: new THREE.Color(0x9cc3dc) },
      hs: { value: 0 },
      camera_ned: { value: new THREE.Vector3() },
    };
    const material = new THREE.ShaderMaterial({
      uniforms: this.uniforms, vertexShader: vertex_shader, fragmentShader: fragment_shader, side: THREE.DoubleSide,
    });
    this.mesh = new THREE.Mesh(geometry, material);
    this.mesh.frustumCulled = false;
    this.components = [];
    this.key = '';
  }

  // Re-derives the components when Hs, Tp or direction change.
  set_sea_state(hs, tp, from_rad) {
    const key = `${hs}|${tp}|${from_rad}`;
    if (key === this.key) return;
    this.key = key;
    this.components = sea_components(hs, tp, from_rad);
    this.uniforms.hs.value = hs || 0;
    for (let i = 0; i < SEA_COMPONENTS; ++i) {
      const c = this.components[i];
      if (c) {
        this.uniforms.wave.value[i].set(c.amplitude_m, c.omega_rad_s, c.k_rad_m, c.phase_rad);
        this.uniforms.direction.value[i].set(Math.cos(c.propagation_rad), Math.sin(c.propagation_rad));
      } else {
        this.uniforms.wave.value[i].set(0, 0, 0, 0);
      }
    }
  }

  // Moves the grid under the camera's target in whole cells (so the pattern stays fixed on the earth) and sets time.
  update(t_s, centre_north, centre_east, camera_ned) {
    this.uniforms.time_s.value = t_s;
    if (camera_ned) this.uniforms.camera_ned.value.copy(camera_ned);
    const n = Math.round(centre_north / this.spacing_m) * this.spacing_m;
    const e = Math.round(centre_east / this.spacing_m) * this.spacing_m;
    this.mesh.position.set(n, e, 0);
    this.uniforms.offset_ne.value.set(n, e);
  }

  elevation(north, east, t) { return elevation(this.components, north, east, t); }
}
