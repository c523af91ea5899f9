// The page: the scene, a timeline (play, pause, speed, scrub) and the plots
// of each axis (reference and position, error and command), the cursor
// linked to the scene. Data come embedded in the page or, live, as
// Server-Sent Events from `telecosim run --live`.
import uPlot from 'uplot';
import uPlotCss from 'uplot/dist/uPlot.min.css';
import { Run, decimate } from './data.js';
import { Scene, kTipLink } from './scene.js';

const kPlotBuckets = 1500;
const kRunColours = ['#1f6fd1', '#d1521f', '#2a9d4b'];

function element(tag, attrs = {}, parent = null) {
  const e = document.createElement(tag);
  Object.assign(e, attrs);
  if (parent) parent.appendChild(e);
  return e;
}

class Viewer {
  constructor(data) {
    this.data = data;
    this.runs = data.runs.map((r) => new Run(r));
    this.time = 0;
    this.playing = false;
    this.speed = 1;
    this.follow = data.live;  // live: show the newest row
    this.status = data.live ? { state: 'connecting' } : null;
    document.title = data.title;
    element('style', { textContent: uPlotCss }, document.head);
    const header = document.getElementById('header');
    header.textContent = data.title;
    this.statusLine = element('span', { id: 'status' }, header);
    this.scene = new Scene(document.getElementById('scene'), data.urdf, data.panel, this.runs);
    this.buildTimeline();
    this.buildPlots();
    this.seek(0);
    requestAnimationFrame((t) => this.tick(t));
    if (data.live) this.connect();
  }

  get duration() {
    return Math.max(...this.runs.map((r) => r.duration));
  }

  buildTimeline() {
    const bar = document.getElementById('timeline');
    this.playButton = element('button', { textContent: '▶', title: 'play / pause (space)' }, bar);
    this.playButton.onclick = () => this.toggle();
    const speed = element('select', { title: 'playback speed' }, bar);
    for (const s of [0.25, 0.5, 1, 2, 5, 10, 50]) {
      element('option', { value: s, textContent: `${s}×`, selected: s === 1 }, speed);
    }
    speed.onchange = () => { this.speed = Number(speed.value); };
    this.slider = element('input', { type: 'range', min: 0, max: 1000, value: 0, id: 'scrub' }, bar);
    this.slider.oninput = () => {
      this.follow = false;
      this.seek((this.slider.value / 1000) * this.duration);
    };
    this.clock = element('span', { id: 'clock' }, bar);
    document.addEventListener('keydown', (e) => {
      if (e.code === 'Space') { e.preventDefault(); this.toggle(); }
    });
  }

  toggle() {
    this.playing = !this.playing;
    if (this.playing && this.time >= this.duration) this.time = 0;
    this.playButton.textContent = this.playing ? '❚❚' : '▶';
  }

  tick(now) {
    if (this.playing && this.last !== undefined) {
      const t = this.time + ((now - this.last) / 1000) * this.speed;
      if (t >= this.duration) this.toggle();
      this.seek(Math.min(t, this.duration));
    }
    this.last = now;
    requestAnimationFrame((t) => this.tick(t));
  }

  /** The axes any run records, in the contract's order. */
  axisNames() {
    const names = [];
    for (const run of this.runs) for (const a of run.axes) if (!names.includes(a.name)) names.push(a.name);
    return names;
  }

  buildPlots() {
    const box = document.getElementById('plots');
    this.plots = [];
    const width = () => Math.max(300, box.clientWidth / 2 - 12);
    const sync = uPlot.sync('telecosim');
    for (const axis of this.axisNames()) {
      const row = element('div', { className: 'plot-row' }, box);
      for (const kind of ['position', 'error']) {
        const cell = element('div', { className: 'plot' }, row);
        const series = [{}];
        const sources = [];
        this.runs.forEach((run, i) => {
          const a = run.axes.find((x) => x.name === axis);
          if (!a) return;
          const colour = kRunColours[i % kRunColours.length];
          const tag = this.runs.length > 1 ? ` (${run.name})` : '';
          if (kind === 'position') {
            if (a.ref && i === 0) {
              series.push({ label: `ref${tag}`, stroke: '#555', dash: [6, 4], width: 1.5 });
              sources.push({ run, f: (k) => run.value(a.ref, k) });
            }
            series.push({ label: `q${tag}`, stroke: colour, width: 1.5 });
            sources.push({ run, f: (k) => run.value(a.q, k) });
          } else {
            if (a.ref) {
              series.push({ label: `error${tag}`, stroke: colour, width: 1.5 });
              sources.push({ run, f: (k) => run.value(a.ref, k) - run.value(a.q, k) });
            }
            if (a.cmd) {
              series.push({ label: `cmd${tag}`, stroke: colour, width: 1, dash: [2, 3], scale: 'cmd' });
              sources.push({ run, f: (k) => run.value(a.cmd, k) });
            }
          }
        });
        const unit = this.runs[0].units[this.runs[0].axes.find((x) => x.name === axis)?.q] || '';
        const plot = new uPlot({
          title: kind === 'position' ? `${axis} [${unit}]` : `${axis}: error [${unit}], command [1]`,
          width: width(),
          height: 170,
          cursor: { sync: { key: sync.key }, drag: { x: true, y: false } },
          scales: { x: { time: false }, cmd: { range: [-1.05, 1.05] } },
          axes: [{}, {}, ...(kind === 'error' ? [{ scale: 'cmd', side: 1, grid: { show: false } }] : [])],
          series,
          hooks: {
            setCursor: [(u) => {
              if (this.settingCursor || u.cursor.left < 0 || !this.mouseDown) return;
              this.follow = false;
              this.seek(u.posToVal(u.cursor.left, 'x'));
            }],
          },
        }, [[], ...series.slice(1).map(() => [])], cell);
        plot.over.addEventListener('mousedown', () => { this.mouseDown = true; });
        window.addEventListener('mouseup', () => { this.mouseDown = false; });
        this.plots.push({ plot, sources });
      }
    }
    this.refreshPlots();
  }

  /**
   * Plot data, decimated, on the first run's time axis: another run's
   * series is sampled at those times (its row at or before each; a gap
   * past its end), so runs recorded on other time grids line up.
   */
  refreshPlots() {
    for (const { plot, sources } of this.plots) {
      const run = this.runs[0];
      const n = run.length;
      const series = sources.map((s) => {
        const out = new Float64Array(n);
        for (let k = 0; k < n; ++k) {
          if (s.run === run) {
            out[k] = s.f(k);
          } else {
            const t = run.time[k];
            out[k] = s.run.length && t <= s.run.duration ? s.f(s.run.rowAt(t)) : NaN;
          }
        }
        return out;
      });
      const data = decimate(run.time.slice(0, n), series, kPlotBuckets);
      for (let i = 1; i < data.length; ++i) {
        data[i] = data[i].map((v) => (Number.isFinite(v) ? v : null));  // uPlot's gap
      }
      plot.setData(data);
    }
  }

  seek(t) {
    this.time = Math.max(0, t);
    const saturatedLinks = (run, row) => run.axes
      .filter((a) => a.saturated && a.link)
      .map((a) => [a.link, run.value(a.saturated, row) > 0.5]);
    this.runs.forEach((run, i) => {
      if (!run.length) return;
      const row = run.rowAt(this.time);
      const joints = run.jointValues(run.pose, row);
      const ref = run.refPose ? run.jointValues(run.refPose, row) : null;
      const swing = run.swing ? [run.value(run.swing[0], row), run.value(run.swing[1], row)] : null;
      const payload = run.payload ? run.value(run.payload, row) : 0;
      this.scene.machines[i].update(joints, ref, swing, payload, saturatedLinks(run, row));
    });
    this.scene.render();
    const d = this.duration;
    this.slider.value = d > 0 ? Math.round((this.time / d) * 1000) : 0;
    this.clock.textContent = `t = ${this.time.toFixed(2)} s / ${d.toFixed(2)} s`;
    this.settingCursor = true;
    for (const { plot } of this.plots) {
      const left = plot.valToPos(this.time, 'x');
      if (Number.isFinite(left)) plot.setCursor({ left, top: 10 });
    }
    this.settingCursor = false;
    this.showStatus();
  }

  showStatus() {
    const parts = [];
    for (const run of this.runs) {
      if (!run.fault || !run.length) continue;
      const row = run.rowAt(this.time);
      if (run.value(run.fault, row) > 0.5) parts.push(`FAULT (${run.name}) at t = ${run.time[row].toFixed(2)} s`);
    }
    if (this.status) {
      const s = this.status;
      parts.push(s.state === 'running'
        ? `live: t = ${s.time.toFixed(2)} s, ${s.real_time_factor.toFixed(1)}× real time, ` +
          `${s.deadline_misses} deadline misses, ${s.dropped} rows not sent`
        : `live: ${s.state}${s.message ? ': ' + s.message : ''}`);
    }
    this.statusLine.textContent = parts.join(' · ');
    this.statusLine.className = parts.some((p) => p.startsWith('FAULT') || p.includes('fault')) ? 'fault' : '';
  }

  /** Live: rows arrive as SSE 'rows' events; status as 'status'. */
  connect() {
    const source = new EventSource('events');
    const run = this.runs[0];
    let pending = false;
    source.addEventListener('rows', (e) => {
      run.append(JSON.parse(e.data));
      if (!pending) {
        pending = true;
        setTimeout(() => { pending = false; this.refreshPlots(); }, 200);
      }
      if (this.follow) this.seek(run.duration);
    });
    source.addEventListener('status', (e) => {
      this.status = JSON.parse(e.data);
      if (this.status.state !== 'running') source.close();
      this.showStatus();
    });
    source.onerror = () => {
      if (this.status && this.status.state === 'running') this.status = { state: 'disconnected' };
      this.showStatus();
    };
  }

  /** What a test reads back: the scene's joint values and the tip. */
  state(machine = 0) {
    const m = this.scene.machines[machine];
    const joints = {};
    for (const [name, joint] of Object.entries(m.robot.joints)) {
      if (joint.jointType !== 'fixed') joints[name] = joint.jointValue[0];
    }
    const run = this.runs[machine];
    return {
      time: this.time,
      row: run.rowAt(this.time),
      rows: run.length,
      joints,
      tip: m.linkPosition(kTipLink),
      ghost_visible: m.ghost ? m.ghost.visible : false,
    };
  }
}

const data = JSON.parse(document.getElementById('telecosim-data').textContent);
const viewer = new Viewer(data);
window.telecosim = {
  viewer,
  seek: (t) => viewer.seek(t),
  state: (machine) => viewer.state(machine),
  machineBox: (machine) => viewer.scene.machineBox(machine),
  ready: true,
};
