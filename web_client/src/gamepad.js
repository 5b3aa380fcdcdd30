// Crane joysticks through the browser Gamepad API (standard mapping): left stick x = slew, left stick y = main boom,
// right stick x = telescope, right stick y = outer boom; right trigger minus left trigger = winch. Each stick has a
// radial dead zone (the stick's distance from centre, not each axis alone) rescaled so the output starts at 0 at the
// edge of the zone and reaches 1 at full deflection.

export const DEAD_ZONE = 0.15;

// Radial dead zone of a stick (x, y in [-1, 1]): [x', y'] with |(x', y')| = (r - dz) / (1 - dz) for r > dz, else 0.
export function radial_dead_zone(x, y, dz = DEAD_ZONE) {
  const r = Math.hypot(x, y);
  if (!(r > dz)) return [0, 0];
  const scaled = Math.min(1, (r - dz) / (1 - dz));
  return [(x / r) * scaled, (y / r) * scaled];
}

function trigger(pad, index) {
  const b = pad.buttons && pad.buttons[index];
  if (!b) return 0;
  const v = typeof b === 'object' ? b.value : b;
  return v > 0.05 ? v : 0;
}

// The first connected gamepad's crane command as normalised values in [-1, 1], or null when there is none.
// Stick up (negative y on the standard mapping) raises the boom: y is negated.
export function read_gamepad() {
  if (!navigator.getGamepads) return null;
  let pads;
  try { pads = navigator.getGamepads(); } catch (e) { return null; }
  const pad = [...(pads || [])].find((p) => p && p.connected !== false && p.axes && p.axes.length >= 4);
  if (!pad) return null;
  const [lx, ly] = radial_dead_zone(pad.axes[0], pad.axes[1]);
  const [rx, ry] = radial_dead_zone(pad.axes[2], pad.axes[3]);
  return {
    id: pad.id || 'gamepad',
    slew: lx,
    main_boom: -ly,
    telescope: rx,
    outer_boom: -ry,
    winch: trigger(pad, 7) - trigger(pad, 6),
  };
}
