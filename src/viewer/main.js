// The page: reads the embedded game (and decisions), then wires the field, the time line, the
// panels, the buttons, the keys, the mouse and the URL fragment together. window.viewer exposes a
// few read-only hooks for the end-to-end tests and the benchmark.

import { readGameBytes, base64ToBytes } from './loader.js';
import { FieldView } from './view.js';
import { Renderer } from './renderer.js';
import { Timeline } from './timeline.js';
import { buildDecisions } from './decisions.js';
import { drawDecisions, decisionPanelHtml, decisionListItemText, LINGER_CYCLES } from './overlay.js';
import { Playback, SPEEDS, keyAction, cycleFromHash } from './controls.js';
import { P, PLAYER_SLOTS, sideOfSlot, unumOfSlot } from './model.js';

const $ = (id) => document.getElementById(id);

function showMessage(text, kind) {
  const box = $('message');
  box.textContent = text;
  box.className = kind;
  box.hidden = false;
}

class App {
  constructor(model, decisions) {
    this.model = model;
    this.decisions = decisions;
    this.view = new FieldView();
    this.canvas = $('field');
    this.renderer = new Renderer(this.canvas, this.view);
    this.renderer.goalWidth = model.param('goal_width', 14.02);
    this.timeline = new Timeline($('timeline'));
    this.timeline.setGame(model, decisions);
    this.playback = new Playback(model.frameCount, model.param('simulator_step', 100));
    this.follow = -1;
    this.showDecisions = decisions !== null;
    this.dirty = true;
    this.stats = { rendered: 0, startFrame: 0, startTime: 0 };
    this.lastPanelKey = '';
  }

  start() {
    this.bindButtons();
    this.bindKeys();
    this.bindMouse();
    this.fillDecisionList();
    const resize = () => {
      for (const c of [this.canvas, $('timeline')]) {
        c.width = Math.max(1, c.clientWidth);
        c.height = Math.max(1, c.clientHeight);
      }
      this.view.resize(this.canvas.width, this.canvas.height);
      this.dirty = true;
    };
    new ResizeObserver(resize).observe(this.canvas);
    resize();
    const fromHash = () => {
      const cycle = cycleFromHash(location.hash);
      if (cycle !== null) this.seekCycle(cycle);
    };
    window.addEventListener('hashchange', fromHash);
    fromHash();
    const loop = (now) => {
      if (this.playback.tick(now)) this.dirty = true;
      if (this.dirty) this.draw();
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  get frame() {
    return this.playback.frame;
  }

  seek(frame) {
    this.playback.seek(frame);
    this.dirty = true;
  }

  seekCycle(cycle) {
    this.seek(this.model.frameOfCycle(cycle));
  }

  act(action) {
    const pb = this.playback;
    const m = this.model;
    const cycle = m.time[this.frame];
    switch (action) {
      case 'toggle-play': pb.playing ? pb.pause() : pb.play(); break;
      case 'step-forward': pb.step(1); break;
      case 'step-back': pb.step(-1); break;
      case 'faster': pb.faster(); break;
      case 'slower': pb.slower(); break;
      case 'next-goal': {
        const g = m.goalFrames().find((x) => x.frame > this.frame);
        if (g) this.seek(g.frame);
        break;
      }
      case 'previous-goal': {
        const g = m.goalFrames().filter((x) => x.frame < this.frame).pop();
        if (g) this.seek(g.frame);
        break;
      }
      case 'next-decision': case 'previous-decision': {
        if (!this.decisions) break;
        const d = action === 'next-decision' ? this.decisions.next(cycle) : this.decisions.previous(cycle);
        if (d) {
          pb.pause();
          this.seekCycle(d.cycle);
        }
        break;
      }
      case 'toggle-view-cones': this.toggle('viewCones'); break;
      case 'toggle-stamina': this.toggle('stamina'); break;
      case 'toggle-offside': this.toggle('offside'); break;
      case 'toggle-decisions': this.showDecisions = !this.showDecisions && this.decisions !== null; break;
      case 'unfollow': this.follow = -1; break;
      case 'first': this.seek(0); break;
      case 'last': this.seek(m.frameCount - 1); break;
      case 'reset-zoom': this.view.reset(); this.follow = -1; break;
      default: return false;
    }
    this.dirty = true;
    return true;
  }

  toggle(option) {
    this.renderer.options[option] = !this.renderer.options[option];
  }

  bindButtons() {
    for (const button of document.querySelectorAll('[data-action]')) {
      button.addEventListener('click', () => this.act(button.dataset.action));
    }
    const speed = $('speed');
    speed.innerHTML = SPEEDS.map((s) => `<option value="${s}">x${s}</option>`).join('');
    speed.addEventListener('change', () => {
      this.playback.setSpeed(Number(speed.value));
      this.dirty = true;
    });
    for (const [id, option] of [['opt-cones', 'viewCones'], ['opt-stamina', 'stamina'], ['opt-offside', 'offside']]) {
      $(id).addEventListener('change', (e) => {
        this.renderer.options[option] = e.target.checked;
        this.dirty = true;
      });
    }
    $('opt-decisions').disabled = this.decisions === null;
    $('opt-decisions').addEventListener('change', (e) => {
      this.showDecisions = e.target.checked && this.decisions !== null;
      this.dirty = true;
    });
  }

  bindKeys() {
    window.addEventListener('keydown', (event) => {
      if (event.target instanceof HTMLSelectElement || event.target instanceof HTMLInputElement) {
        if (event.key !== ' ' && !event.key.startsWith('Arrow')) return;
      }
      const action = keyAction(event);
      if (action && this.act(action)) event.preventDefault();
    });
  }

  bindMouse() {
    const c = this.canvas;
    let drag = null;
    c.addEventListener('mousedown', (e) => {
      drag = { x: e.offsetX, y: e.offsetY, moved: false };
    });
    c.addEventListener('mousemove', (e) => {
      if (!drag) return;
      const dx = e.offsetX - drag.x;
      const dy = e.offsetY - drag.y;
      if (!drag.moved && Math.hypot(dx, dy) < 4) return;
      drag.moved = true;
      this.follow = -1;
      this.view.panBy(dx, dy);
      drag.x = e.offsetX;
      drag.y = e.offsetY;
      this.dirty = true;
    });
    window.addEventListener('mouseup', (e) => {
      if (drag && !drag.moved && e.target === c) this.clickAt(e.offsetX, e.offsetY);
      drag = null;
    });
    c.addEventListener('wheel', (e) => {
      e.preventDefault();
      this.view.zoomAt(e.offsetX, e.offsetY, e.deltaY < 0 ? 1.2 : 1 / 1.2);
      this.dirty = true;
    }, { passive: false });
    c.addEventListener('dblclick', () => this.act('reset-zoom'));
    const t = $('timeline');
    let seeking = false;
    const seekAt = (e) => this.seek(this.timeline.frameAtX(e.offsetX * (t.width / t.clientWidth)));
    t.addEventListener('mousedown', (e) => {
      seeking = true;
      seekAt(e);
    });
    t.addEventListener('mousemove', (e) => {
      if (seeking) seekAt(e);
      const f = this.timeline.frameAtX(e.offsetX);
      t.title = `cycle ${this.model.time[f]}`;
    });
    window.addEventListener('mouseup', () => {
      seeking = false;
    });
  }

  // Click on a player: follow it (the view stays centred on it); elsewhere: stop following.
  clickAt(sx, sy) {
    const m = this.model;
    const f = this.frame;
    let best = -1;
    let bestDistance = Infinity;
    for (let s = 0; s < PLAYER_SLOTS; s++) {
      if (m.playerState(f, s) === 0) continue;
      const o = m.playerOffset(f, s);
      const d = Math.hypot(this.view.screenX(m.players[o + P.x]) - sx, this.view.screenY(m.players[o + P.y]) - sy);
      const reach = this.renderer.bodyRadius(m.kickableDistance(m.players[o + P.type])) + 4;
      if (d <= reach && d < bestDistance) {
        best = s;
        bestDistance = d;
      }
    }
    this.follow = best;
    this.dirty = true;
  }

  activeDecisions() {
    if (!this.showDecisions || !this.decisions) return [];
    return this.decisions.activeAt(this.model.time[this.frame], LINGER_CYCLES);
  }

  draw() {
    this.dirty = false;
    const m = this.model;
    const f = this.frame;
    if (this.follow >= 0 && m.playerState(f, this.follow) !== 0) {
      const o = m.playerOffset(f, this.follow);
      this.view.centreOn(m.players[o + P.x], m.players[o + P.y]);
    }
    this.renderer.drawFrame(m, f, this.follow);
    const active = this.activeDecisions();
    if (active.length > 0) drawDecisions(this.renderer.ctx, this.view, m, f, active, m.time[f]);
    this.timeline.draw(f);
    this.updatePanels(f, active);
    this.stats.rendered++;
  }

  updatePanels(f, active) {
    const m = this.model;
    const score = [m.score[2 * f], m.score[2 * f + 1]];
    $('team-l').textContent = m.teamNames[0] || 'left';
    $('team-r').textContent = m.teamNames[1] || 'right';
    $('score').textContent = `${score[0]} - ${score[1]}`;
    $('playmode').textContent = m.playModeAt(f);
    $('cycle').textContent = String(m.time[f]);
    $('play').textContent = this.playback.playing ? '\u275a\u275a' : '\u25b6';
    $('speed').value = String(this.playback.speed);
    $('following').textContent = this.follow >= 0
      ? `following ${sideOfSlot(this.follow) === 'l' ? m.teamNames[0] : m.teamNames[1]} #${unumOfSlot(this.follow)}` : '';
    $('opt-cones').checked = this.renderer.options.viewCones;
    $('opt-stamina').checked = this.renderer.options.stamina;
    $('opt-offside').checked = this.renderer.options.offside;
    $('opt-decisions').checked = this.showDecisions;
    const key = `${f}/${active.map((d) => d.cycle + ':' + d.unum).join(',')}`;
    if (key === this.lastPanelKey) return;
    this.lastPanelKey = key;
    $('referee').innerHTML = m.refereeLog(f, 6).map((r) => `<li>${r.time}: ${escapeHtml(r.text)}</li>`).join('');
    if (this.decisions) $('decision-panel').innerHTML = decisionPanelHtml(active, m.teamNames);
  }

  fillDecisionList() {
    const list = $('decision-list');
    if (!this.decisions) {
      $('decisions-box').hidden = true;
      return;
    }
    const items = this.decisions.decisions.map((d, i) =>
      `<li data-index="${i}">${escapeHtml(decisionListItemText(d, this.model.teamNames))}</li>`);
    list.innerHTML = items.join('');
    list.addEventListener('click', (e) => {
      const li = e.target.closest('li');
      if (!li) return;
      this.playback.pause();
      this.seekCycle(this.decisions.decisions[Number(li.dataset.index)].cycle);
    });
    if (this.decisions.notes.length > 0) $('decision-notes').textContent = this.decisions.notes.join('; ');
  }

  // Where a field point is on the canvas (CSS pixels from the canvas's top left), for the tests.
  fieldToScreen(x, y) {
    return { x: this.view.screenX(x), y: this.view.screenY(y) };
  }
}

function escapeHtml(text) {
  return String(text).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}

function embeddedDecisionFiles() {
  const node = $('decisions-data');
  if (!node || !node.textContent.trim()) return null;
  return JSON.parse(node.textContent);
}

async function load() {
  const started = performance.now();
  const bar = $('progress-bar');
  // times in ms: scriptStart from the navigation, decode (base64) and read (gunzip + parse) durations
  const result = { loadMs: null, scriptStartMs: started, decodeMs: null, readMs: null, error: null, warning: null };
  window.viewer = { result, app: null };
  try {
    const pieces = [...document.querySelectorAll('script.rcg-data')].map((e) => e.textContent);
    const bytes = base64ToBytes(pieces.join(''));
    result.decodeMs = performance.now() - started;
    const read = await readGameBytes(bytes, (share) => {
      bar.style.width = `${Math.round(share * 100)}%`;
    });
    result.readMs = performance.now() - started - result.decodeMs;
    $('progress').hidden = true;
    if (read.error) {
      result.error = read.error;
      showMessage(`Cannot show ${document.title}: ${read.error}`, 'error');
      return;
    }
    let decisions = null;
    const files = embeddedDecisionFiles();
    if (files) {
      try {
        decisions = buildDecisions(read.model, files, files.sides ?? {});
      } catch (error) {
        result.warning = `decisions not shown: ${error.message}`;
      }
    }
    const app = new App(read.model, decisions);
    window.viewer.app = app;
    app.start();
    const warnings = [read.warning, result.warning].filter(Boolean);
    if (warnings.length > 0) {
      result.warning = warnings.join('; ');
      showMessage(result.warning, 'warning');
    }
  } catch (error) {
    result.error = `unexpected failure: ${error.message}`;
    $('progress').hidden = true;
    showMessage(`Cannot show ${document.title}: ${result.error}`, 'error');
  } finally {
    result.loadMs = performance.now() - started;
    document.body.dataset.state = result.error ? 'error' : 'ready';
  }
}

load();
