// Where the field is on the screen: field metres to canvas pixels and back, with zoom and pan.
// The field's y grows downward on the screen, as rcssmonitor draws it, so no axis is flipped.

export const FIELD = Object.freeze({
  length: 105, width: 68, penaltyLength: 16.5, penaltyWidth: 40.32, goalAreaLength: 5.5,
  goalAreaWidth: 18.32, centreCircle: 9.15, penaltySpot: 11, cornerArc: 1, goalDepth: 2.44,
});

// The area shown at zoom 1: the field and a margin around it (the ball leaves the field).
const SHOWN_LENGTH = 112;
const SHOWN_WIDTH = 75;

export class FieldView {
  constructor() {
    this.width = 1;
    this.height = 1;
    this.zoom = 1;
    this.centreX = 0;
    this.centreY = 0;
  }

  resize(width, height) {
    this.width = width;
    this.height = height;
  }

  // Pixels per metre.
  get scale() {
    return this.zoom * Math.min(this.width / SHOWN_LENGTH, this.height / SHOWN_WIDTH);
  }

  screenX(x) {
    return this.width / 2 + (x - this.centreX) * this.scale;
  }

  screenY(y) {
    return this.height / 2 + (y - this.centreY) * this.scale;
  }

  fieldX(sx) {
    return this.centreX + (sx - this.width / 2) / this.scale;
  }

  fieldY(sy) {
    return this.centreY + (sy - this.height / 2) / this.scale;
  }

  // Zooms by `factor` keeping the field point under (sx, sy) where it is.
  zoomAt(sx, sy, factor) {
    const fx = this.fieldX(sx);
    const fy = this.fieldY(sy);
    this.zoom = Math.min(40, Math.max(0.5, this.zoom * factor));
    this.centreX = fx - (sx - this.width / 2) / this.scale;
    this.centreY = fy - (sy - this.height / 2) / this.scale;
  }

  panBy(dxPixels, dyPixels) {
    this.centreX -= dxPixels / this.scale;
    this.centreY -= dyPixels / this.scale;
  }

  centreOn(x, y) {
    this.centreX = x;
    this.centreY = y;
  }

  reset() {
    this.zoom = 1;
    this.centreX = 0;
    this.centreY = 0;
  }

  key() {
    return `${this.width}x${this.height}@${this.zoom},${this.centreX},${this.centreY}`;
  }
}
