// Playback clock, keys and URL fragment of the page.
import test from 'node:test';
import assert from 'node:assert/strict';
import { Playback, SPEEDS, keyAction, cycleFromHash } from '../../src/viewer/controls.js';
import { FieldView } from '../../src/viewer/view.js';

test('keys as rcssmonitor has them, and the decision keys', () => {
  const k = (key, ctrlKey = false) => keyAction({ key, ctrlKey });
  assert.equal(k(' '), 'toggle-play');
  assert.equal(k('ArrowRight'), 'step-forward');
  assert.equal(k('ArrowLeft'), 'step-back');
  assert.equal(k('ArrowRight', true), 'faster');
  assert.equal(k('ArrowLeft', true), 'slower');
  assert.equal(k('g'), 'next-goal');
  assert.equal(k('g', true), 'previous-goal');
  assert.equal(k('n'), 'next-decision');
  assert.equal(k('p'), 'previous-decision');
  assert.equal(k('n', true), null);
  assert.equal(k('x'), null);
});

test('#t=CYCLE', () => {
  assert.equal(cycleFromHash('#t=1234'), 1234);
  assert.equal(cycleFromHash('#follow=l7&t=55'), 55);
  assert.equal(cycleFromHash('#t=abc'), null);
  assert.equal(cycleFromHash(''), null);
});

test('playback: 10 records a second at x1, 160 at x16, stops at the end', () => {
  const pb = new Playback(1000);
  pb.play();
  pb.tick(0);
  pb.tick(100);
  assert.equal(pb.frame, 1);
  while (pb.speed < 16) pb.faster();
  pb.faster();
  assert.equal(pb.speed, 16);
  pb.tick(200);
  assert.equal(pb.frame, 17);
  for (let t = 300; t < 9000; t += 100) pb.tick(t);
  assert.equal(pb.frame, 999);
  assert.equal(pb.playing, false);
  while (pb.speed > SPEEDS[0]) pb.slower();
  assert.equal(pb.speed, 0.25);
  pb.step(-5);
  assert.equal(pb.frame, 994);
  pb.seek(-3);
  assert.equal(pb.frame, 0);
});

test('field view: y grows downward, zoom keeps the point under the mouse', () => {
  const v = new FieldView();
  v.resize(1120, 750);
  assert.equal(v.scale, 10);
  assert.equal(v.screenX(0), 560);
  assert.ok(v.screenY(10) > v.screenY(-10));
  const before = [v.fieldX(300), v.fieldY(200)];
  v.zoomAt(300, 200, 2);
  assert.equal(v.scale, 20);
  assert.ok(Math.abs(v.fieldX(300) - before[0]) < 1e-9 && Math.abs(v.fieldY(200) - before[1]) < 1e-9);
});
