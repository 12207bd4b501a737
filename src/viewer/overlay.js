// The learners' decisions on the field and in the side panel: a line from the passer to every
// option, coloured by pi, the chosen one thick; the panel lists each option's U1..U5 and pi.

import { P, slotOf } from './model.js';
import { probabilityColour } from './decisions.js';

// A decision stays drawn this many cycles after it was made, fading, so it can be seen in play.
export const LINGER_CYCLES = 8;

export function drawDecisions(ctx, view, model, frame, active, currentCycle) {
  for (const d of active) {
    const age = currentCycle - d.cycle;
    ctx.globalAlpha = Math.max(0.25, 1 - age / (LINGER_CYCLES + 1));
    // from the passer as the game shows it; to where the passer believed each receiver was
    const o = model.playerOffset(frame, slotOf(d.side, d.unum));
    const fromX = model.playerState(frame, slotOf(d.side, d.unum)) ? model.players[o + P.x] : d.passer.x;
    const fromY = model.playerState(frame, slotOf(d.side, d.unum)) ? model.players[o + P.y] : d.passer.y;
    const sx = view.screenX(fromX);
    const sy = view.screenY(fromY);
    const ordered = [...d.options].sort((a, b) => Number(a.chosen) - Number(b.chosen));
    for (const option of ordered) {
      const tx = view.screenX(option.target.x);
      const ty = view.screenY(option.target.y);
      const colour = probabilityColour(option.probability);
      ctx.strokeStyle = colour;
      ctx.fillStyle = colour;
      if (option.dribble) {
        ctx.beginPath();
        ctx.arc(sx, sy, option.chosen ? 16 : 13, 0, 2 * Math.PI);
        ctx.lineWidth = option.chosen ? 5 : 2;
        ctx.stroke();
        continue;
      }
      if (option.chosen) {
        ctx.lineWidth = 7;
        ctx.strokeStyle = '#000000';
        ctx.beginPath();
        ctx.moveTo(sx, sy);
        ctx.lineTo(tx, ty);
        ctx.stroke();
        ctx.strokeStyle = colour;
      }
      ctx.lineWidth = option.chosen ? 5 : 2;
      ctx.beginPath();
      ctx.moveTo(sx, sy);
      ctx.lineTo(tx, ty);
      ctx.stroke();
      ctx.beginPath();
      ctx.arc(tx, ty, option.chosen ? 5 : 3, 0, 2 * Math.PI);
      ctx.fill();
    }
  }
  ctx.globalAlpha = 1;
}

const fmt = (v, digits) => (typeof v === 'number' && Number.isFinite(v) ? v.toFixed(digits) : '?');

function receiverText(option, d) {
  if (option.dribble) return `#${d.unum} (self)`;
  return option.receiver >= 1 ? `#${option.receiver}` : '? (unknown)';
}

// The panel's HTML for the decisions drawn now (newest first).
export function decisionPanelHtml(active, teamNames) {
  if (active.length === 0) return '<p class="none">no decision at this moment</p>';
  const parts = [];
  for (const d of [...active].reverse()) {
    const team = d.side === 'l' ? teamNames[0] || 'left' : teamNames[1] || 'right';
    const head = `<h3>cycle ${d.cycle}: ${team} #${d.unum} ${d.action === 'dribble' ? 'dribbles' : `passes to ${d.receiver >= 1 ? '#' + d.receiver : '?'}`}</h3>`;
    const rows = d.options.map((o) => {
      const cells = o.u.map((u) => `<td>${fmt(u, 2)}</td>`).join('');
      const swatch = `<span class="swatch" style="background:${probabilityColour(o.probability)}"></span>`;
      return `<tr class="${o.chosen ? 'chosen' : ''}"><td>${o.chosen ? '&#9654;' : ''}</td><td>${receiverText(o, d)}</td>` +
        `<td>${swatch}${fmt(o.probability, 3)}</td>${cells}</tr>`;
    }).join('');
    const note = d.complete ? '' : '<p class="note">this log has no per-option rows: the chosen option only</p>';
    parts.push(`${head}<table class="options"><thead><tr><th></th><th>to</th><th>&pi;</th><th>U1</th><th>U2</th>` +
      `<th>U3</th><th>U4</th><th>U5</th></tr></thead><tbody>${rows}</tbody></table>${note}`);
  }
  return parts.join('');
}

export function decisionListItemText(d, teamNames) {
  const team = d.side === 'l' ? teamNames[0] || 'L' : teamNames[1] || 'R';
  const what = d.action === 'dribble' ? 'dribble' : `to #${d.receiver >= 1 ? d.receiver : '?'}`;
  return `${d.cycle}  ${team} #${d.unum} ${what}  (\u03c0 ${fmt(d.probability, 2)})`;
}
