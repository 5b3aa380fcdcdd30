// Forward kinematics of the knuckle-boom crane of the public Gunnerus co-simulation model ("Palfinger PK 65002 M",
// docs/models/crane.md): joint angles from cylinder lengths by the law of cosines (the cylinders' fixed mounting) and
// the tip in the crane frame (x along the slew zero, z up). Used to pose the booms in the 3-D view from the crane's
// state[1..4] = theta1, cl1, cl2, cl3 when the scenario's crane has no joint-angle outputs. The link dimensions
// {a, b, c, l0, l1, l2, l3} are the crane model's geometry parameters, read from the catalogue (main.js): no copy here.

const A1 = Math.hypot(1.4, 0.5);
const ALPHA = Math.atan(0.5 / 1.4);
const B2 = Math.hypot(0.34, 0.36);
const BETA = 0.814;
const GAMMA = Math.atan(0.4 / 1.55);

function acos_clamped(x) { return Math.acos(Math.max(-1, Math.min(1, x))); }

// Main boom angle theta2 (rad) from the main cylinder length cl1 (m).
export function theta2_from_cl1(cl1) {
  return acos_clamped((A1 * A1 + 0.25 - cl1 * cl1) / (2 * A1 * 0.5)) + ALPHA - Math.PI / 2;
}

// Outer boom angle theta3 (rad) from the outer cylinder length cl2 (m).
export function theta3_from_cl2(cl2) {
  return acos_clamped((1.55 * 1.55 + B2 * B2 - cl2 * cl2) / (2 * 1.55 * B2)) - BETA - GAMMA;
}

// Tip position in the crane frame for joints {theta1, theta2, theta3, d4} and link dimensions g.
export function tip_crane_frame(q, g) {
  const s = q.theta2 + q.theta3;
  const rho = -g.a + g.l2 * Math.cos(q.theta2) + g.c * Math.cos(s) + (g.l3 + q.d4) * Math.sin(s);
  return {
    x: rho * Math.cos(q.theta1) + g.b * Math.sin(q.theta1),
    y: rho * Math.sin(q.theta1) - g.b * Math.cos(q.theta1),
    z: g.l0 + g.l1 + g.l2 * Math.sin(q.theta2) + g.c * Math.sin(s) - (g.l3 + q.d4) * Math.cos(s),
  };
}

// Joints from the crane's state vector [theta1, cl1, cl2, cl3].
export function joints_from_state(theta1, cl1, cl2, cl3) {
  return { theta1, theta2: theta2_from_cl1(cl1), theta3: theta3_from_cl2(cl2), d4: cl3 };
}
