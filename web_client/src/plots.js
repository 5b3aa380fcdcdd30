// Live plots (uPlot) over a ring buffer of telemetry. Each plot lists series by variable name (or a function of the
// frame); a plot whose variables the scenario lacks shows "n/a". Drag to zoom (that plot then holds still until a
// double-click), "Pause plots" freezes all, "CSV" exports exactly the points that plot shows.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

const COLOURS = ['#4fb3ff', '#ff7a45', '#3ecf7a', '#d36bff', '#ffd21f', '#ff5a8a', '#7ae0e0', '#c0c0c0'];
const CAPACITY = 12000; // points kept per series (10 min at 20 Hz)

// A fixed-capacity ring of (t, values...) for all plotted series.
class Ring {
  constructor(width) {
    this.width = width;
    this.t = new Float64Array(CAPACITY);
    this.v = Array.from({ length: width }, () => new Float64Array(CAPACITY));
    this.start = 0;
    this.length = 0;
  }
  clear() { this.start = 0; this.length = 0; }
  push(t, values) {
    const i = (this.start + this.length) % CAPACITY;
    this.t[i] = t;
    for (let k = 0; k < this.width; ++k) this.v[k][i] = values[k] === undefined ? NaN : values[k];
    if (this.length < CAPACITY) this.length += 1; else this.start = (this.start + 1) % CAPACITY;
  }
  last_t() { return this.length ? this.t[(this.start + this.length - 1) % CAPACITY] : -Infinity; }
  // Arrays of the points with t >= t_min, in order; NaN becomes null (a gap in uPlot).
  window(t_min, columns) {
    const out_t = [];
    const out = columns.map(() => []);
    for (let j = 0; j < this.length; ++j) {
      const i = (this.start + j) % CAPACITY;
      if (this.t[i] < t_min) continue;
      out_t.push(this.t[i]);
      for (let c = 0; c < columns.length; ++c) { const x = this.v[columns[c]][i]; out[c].push(Number.isNaN(x) ? null : x); }
    }
    return [out_t, ...out];
  }
}

// Plot definitions: series value(frame, catalogue) -> number | undefined; names lists the variables it needs.
function variable(label, name, scale = 1) {
  return { label, names: [name], value: (f) => { const x = f.value(name); return x === undefined ? undefined : x * scale; } };
}
const DEG = 180 / Math.PI;

export function plot_definitions(catalogue) {
  const vm = 'vesselModel.cgShipMotion';
  const setpoint = (axis) => catalogue.first(
    `waypointProvider.targetWP.${axis}`, `dpController.ref.${axis}`, ...catalogue.matching(new RegExp(`\\.ref\\.${axis}$`)));
  const thruster_series = catalogue.matching(/^(azimuth\d+|tunnelThruster)\.output_force_(surge|sway)$/).slice(0, 8)
    .map((n) => variable(n.replace('.output_force_', ' F').replace('tunnelThruster', 'tunnel'), n, 1e-3));
  const power = ['Ptot', 'available_power'].map((v) => catalogue.first(`powerPlant.${v}`, ...catalogue.matching(new RegExp(`\\.${v}$`))))
    .filter(Boolean).map((n) => variable(n.split('.').pop(), n, 1e-3));
  const tension = catalogue.first('crane.wireTension', 'crane.wire_tension', 'crane.tension', ...catalogue.matching(/^crane\..*[Tt]ension/));
  const wire_len = catalogue.first('crane.wireLength', 'crane.wire_length', ...catalogue.matching(/^crane\..*[Ll]ength$/));
  const defs = [
    { id: 'motion', title: 'Roll / pitch [deg], heave [m]', series: [
      variable('roll', `${vm}.angularDisplacement.roll`, DEG), variable('pitch', `${vm}.angularDisplacement.pitch`, DEG),
      variable('heave', `${vm}.ned.down`, -1)] },
    { id: 'position', title: 'Position vs DP set-point [m]', series: [
      variable('north', `${vm}.ned.north`), variable('east', `${vm}.ned.east`),
      ...(setpoint('north') ? [variable('sp north', setpoint('north'))] : []),
      ...(setpoint('east') ? [variable('sp east', setpoint('east'))] : [])] },
    { id: 'tip_ned', title: 'Crane tip NED [m]', series: [1, 2, 3].map((i) => variable('NED'[i - 1], `crane.tipPosition[${i}]`)) },
    { id: 'tip_ship', title: 'Crane tip ship frame [m]', series: [1, 2, 3].map((i) => variable('xyz'[i - 1], `crane.tipPositionShipFrame[${i}]`)) },
    { id: 'tension', title: 'Wire tension [kN], length [m]', series: [
      ...(tension ? [variable('tension', tension, 1e-3)] : []), ...(wire_len ? [variable('length', wire_len)] : [])] },
    { id: 'thrust', title: 'Thruster forces [kN]', series: thruster_series },
    { id: 'power', title: 'Power [kW]', series: power },
    { id: 'wave', title: 'Wave elevation [m], Hs [m]', series: [variable('elevation', 'vesselModel.wave_elevation'),
      variable('Hs', 'vesselModel.wave_height')] },
  ];
  // Scenarios without a vessel (e.g. the mass-spring-damper example): plot their outputs, a few per instance.
  const used = new Set(defs.flatMap((d) => d.series.flatMap((s) => s.names)));
  const generic = [];
  for (const inst of catalogue.instances()) {
    const outputs = catalogue.names().filter((n) => n.startsWith(`${inst}.`) && !used.has(n)
      && ['output', 'local'].includes(catalogue.get(n).causality) && catalogue.get(n).type !== 'boolean');
    if (outputs.length && !inst.match(/^(vesselModel|crane)$/) && generic.length < 4) {
      generic.push({ id: `generic_${inst}`, title: `${inst} outputs`, series: outputs.slice(0, 6).map((n) => variable(n.slice(inst.length + 1), n)) });
    }
  }
  return [...defs, ...generic];
}

export class Plots {
  constructor(container) {
    this.container = container;
    this.paused = false;
    this.window_s = 60;
    this.plots = [];
    this.ring = null;
    this.last_draw = 0;
  }

  // Rebuilds every plot for a new catalogue (and the variables actually subscribed).
  configure(catalogue, subscribed_names) {
    for (const p of this.plots) if (p.u) p.u.destroy();
    this.container.innerHTML = '';
    const available = new Set(subscribed_names);
    this.definitions = plot_definitions(catalogue).map((d) => ({
      ...d, series: d.series.filter((s) => s.names.every((n) => available.has(n))),
    }));
    // Hide the generic plots of instances that had nothing; keep the named plots visible with "n/a".
    this.definitions = this.definitions.filter((d) => d.series.length || !d.id.startsWith('generic_'));
    // Plots with data first, the "n/a" ones after them (stable otherwise).
    this.definitions.sort((p, q) => (q.series.length > 0) - (p.series.length > 0));
    const columns = [];
    this.plots = this.definitions.map((d) => {
      const card = document.createElement('div');
      card.className = 'plot-card';
      card.dataset.plot = d.id;
      const header = document.createElement('header');
      const title = document.createElement('span');
      title.textContent = d.title;
      const csv = document.createElement('button');
      csv.textContent = 'CSV';
      csv.title = 'export the points shown';
      header.append(title, csv);
      card.append(header);
      this.container.append(card);
      const plot = { def: d, card, columns: [], u: null, zoomed: false };
      if (d.series.length === 0) {
        const na = document.createElement('div');
        na.className = 'na';
        na.textContent = 'n/a in this scenario';
        card.append(na);
        csv.disabled = true;
        return plot;
      }
      for (const s of d.series) { plot.columns.push(columns.length); columns.push(s); }
      const width = Math.max(300, card.clientWidth - 12);
      plot.u = new uPlot({
        width, height: 170,
        scales: { x: { time: false } },
        axes: [{ stroke: '#8aa0b4', grid: { stroke: '#24313f' } }, { stroke: '#8aa0b4', grid: { stroke: '#24313f' }, size: 55 }],
        series: [{ label: 't [s]' }, ...d.series.map((s, i) => ({ label: s.label, stroke: COLOURS[i % COLOURS.length], width: 1.5 }))],
        cursor: { drag: { x: true, y: false } },
        hooks: { setSelect: [(u) => { if (u.select.width > 2) { plot.zoomed = true; card.classList.add('zoomed'); } }] },
        legend: { live: true },
      }, [[], ...d.series.map(() => [])], card);
      plot.u.over.addEventListener('dblclick', () => { plot.zoomed = false; card.classList.remove('zoomed'); this.draw(true); });
      csv.addEventListener('click', () => this.export_csv(plot));
      return plot;
    });
    this.series = columns;
    this.ring = new Ring(columns.length);
    this.resize_observer?.disconnect();
    this.resize_observer = new ResizeObserver(() => {
      for (const p of this.plots) if (p.u) p.u.setSize({ width: Math.max(300, p.card.clientWidth - 12), height: 170 });
    });
    this.resize_observer.observe(this.container);
  }

  push(frame) {
    if (!this.ring) return;
    if (frame.t < this.ring.last_t()) this.ring.clear(); // reset: time went back
    const values = this.series.map((s) => s.value(frame));
    this.ring.push(frame.t, values);
  }

  set_paused(paused) { this.paused = paused; if (!paused) this.draw(true); }

  // Redraws at most 10 times a second (call from the animation loop).
  draw(force = false) {
    if (!this.ring || (this.paused && !force)) return;
    const now = performance.now();
    if (!force && now - this.last_draw < 100) return;
    this.last_draw = now;
    const t_min = this.ring.last_t() - this.window_s;
    for (const p of this.plots) {
      if (!p.u || (p.zoomed && !force)) continue;
      p.u.setData(this.ring.window(t_min, p.columns), true);
    }
  }

  // CSV of the points the plot shows (its current x range), with a header of the series' labels and variables.
  csv_text(plot) {
    const u = plot.u;
    const [t, ...cols] = u.data;
    const x0 = u.scales.x.min, x1 = u.scales.x.max;
    const header = ['t_s', ...plot.def.series.map((s) => `${s.label} (${s.names.join(' ')})`)];
    const lines = [header.map((h) => `"${h}"`).join(',')];
    for (let i = 0; i < t.length; ++i) {
      if (t[i] < x0 || t[i] > x1) continue;
      lines.push([t[i], ...cols.map((c) => (c[i] === null || c[i] === undefined ? '' : c[i]))].join(','));
    }
    return `${lines.join('\n')}\n`;
  }

  export_csv(plot) {
    const blob = new Blob([this.csv_text(plot)], { type: 'text/csv' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = `marops_${plot.def.id}.csv`;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }
}
