// The pose sliders' ranges and limit labels (docs/serve.md, "What the sliders offer").
// The server's `hello` carries, per correction, each posture axis's reachable range from the
// stance (`posture_ranges`: the core's bisection, the same checks as the controller): the
// sliders span exactly that, so that a slider's end is a posture the robot takes, and each
// slider says its ends. While the controller clamps, the label beside a slider says what the
// controller held that axis to ("roll limited to 15.4 deg").

const DEG = Math.PI / 180;
// the angle sliders' names (by convention) -> the controller's axes
const ANGLE_AXIS = { yaw: 'yaw', heading: 'yaw', pitch: 'pitch', roll: 'roll' };
// the frame's posture order: x, y, height (m), roll, pitch, yaw (rad)
const POSTURE_INDEX = { x: 0, y: 1, height: 2, roll: 3, pitch: 4, yaw: 5 };

/** The axis each pose slider commands, for the angle names `names` (a0, a1, a2). */
export function sliderAxes(names) {
  return { 'pose-x': 'x', 'pose-y': 'y', 'pose-z': 'height',
    'pose-a0': ANGLE_AXIS[names[0]], 'pose-a1': ANGLE_AXIS[names[1]], 'pose-a2': ANGLE_AXIS[names[2]] };
}

/** [min, max] of a slider in its units (mm or deg, at its step), inside the reachable range. */
export function sliderBounds(range, axis, step) {
  const scale = axis === 'x' || axis === 'y' || axis === 'height' ? 1000 : 1 / DEG;
  const lo = range[0] * scale, hi = range[1] * scale;
  // rounded inwards to the step: the end is reachable, never beyond
  const inward = (v, up) => (up ? Math.ceil(v / step - 1e-9) : Math.floor(v / step + 1e-9)) * step;
  return [inward(lo, true), inward(hi, false)];
}

export class PostureControls {
  constructor($) {
    this.$ = $;
    this.ranges = null; // {axis: [lo, hi]} for the correction in use
    this.axes = null;
  }

  /** Set every pose slider's min and max to the reachable range of `correction` (from
   * `hello.posture_ranges`), keep its value inside, and say the ends beside it. */
  apply(hello, correction, names) {
    const all = hello.posture_ranges;
    if (!all || !all[correction]) return;
    this.ranges = all[correction];
    this.axes = sliderAxes(names);
    for (const [id, axis] of Object.entries(this.axes)) {
      const el = this.$(id);
      const step = +el.step || 1;
      const [min, max] = sliderBounds(this.ranges[axis], axis, step);
      el.min = min; el.max = max;
      if (+el.value < min) el.value = min;
      if (+el.value > max) el.value = max;
      const unit = axis === 'x' || axis === 'y' || axis === 'height' ? 'mm' : 'deg';
      el.title = `${axis}: the robot reaches ${min} to ${max} ${unit} from its stance (${correction})`;
      el.dataset.reach = `${min},${max}`;
      this.endsLabel(id).textContent = `${min}\u2026${max}`;
    }
  }

  endsLabel(id) {
    let span = document.getElementById(`${id}-ends`);
    if (!span) {
      span = document.createElement('span');
      span.id = `${id}-ends`; span.className = 'ends';
      this.$(id).parentElement.appendChild(span);
    }
    return span;
  }

  limitLabel(id) {
    let span = document.getElementById(`${id}-limit`);
    if (!span) {
      span = document.createElement('span');
      span.id = `${id}-limit`; span.className = 'limit';
      this.$(id).parentElement.appendChild(span);
    }
    return span;
  }

  /** Beside each slider whose axis the controller holds away from the command while it
   * clamps, say where it is held: "roll limited to 15.4 deg". `commanded`: {axis: value} in
   * the controller's units (m, rad). Empty when the command is followed. */
  show(frame, commanded) {
    if (!this.axes || !frame.posture) return;
    const clamped = frame.clamps.length > 0;
    for (const [id, axis] of Object.entries(this.axes)) {
      const held = frame.posture[POSTURE_INDEX[axis]];
      const linear = axis === 'x' || axis === 'y' || axis === 'height';
      const off = Math.abs(held - commanded[axis]);
      const limited = clamped && off > (linear ? 1e-3 : 0.2 * DEG);
      const text = limited ? `${axis} limited to ${linear ? (held * 1000).toFixed(0) : (held / DEG).toFixed(1)} ${linear ? 'mm' : 'deg'}` : '';
      const span = this.limitLabel(id);
      if (span.textContent !== text) span.textContent = text;
    }
  }
}
