/**
 * Paths: click to place points; the curve through them is a Catmull–Rom spline (with α), a
 * natural C2 spline, or a path whose handles are edited by hand (free, aligned or mirrored
 * knots). A marker moves at constant speed (`followPath`, easing on distance) beside one that
 * moves by the raw curve parameter; rotation-minimizing frames are drawn at equal distances;
 * the path is exported as code.
 */
import type { BezierPath, HandleMode, Point2 } from 'casteljau/bezier';
import {
  catmullRom,
  frames,
  moveKnot,
  naturalSpline,
  path,
  setHandle,
  setMode,
} from 'casteljau/bezier';
import type { Scheduler, Tween } from 'casteljau/tween';
import { followPath } from 'casteljau/tween';
import { attr, frameTime, h, labelled, round, s } from './dom';

const W = 640;
const H = 320;
/** One pass along the path (ms). */
const LOOP = 4000;
const FRAME_COUNT = 25;

type Kind = 'catmull-rom' | 'natural' | 'hand';

const TWEEN_IMPORT = "import { followPath, rafClock, Scheduler } from 'casteljau/tween';";

const fmt = (p: Point2) => `{ x: ${round(p.x, 2)}, y: ${round(p.y, 2)} }`;

export function pathsPanel(scheduler: Scheduler): HTMLElement {
  const kind = h(
    'select',
    { 'data-testid': 'path-kind', 'aria-label': 'spline' },
    h('option', { value: 'catmull-rom' }, 'Catmull–Rom'),
    h('option', { value: 'natural' }, 'natural C2'),
    h('option', { value: 'hand' }, 'hand-edited handles'),
  );
  const alpha = h('input', {
    type: 'range',
    min: 0,
    max: 1,
    step: 0.05,
    value: 0.5,
    'data-testid': 'path-alpha',
    'aria-label': 'Catmull–Rom α',
  });
  const alphaText = h('span', { class: 'mono' }, '0.5');
  const mode = h(
    'select',
    { 'data-testid': 'path-mode', 'aria-label': 'handle mode' },
    h('option', { value: 'aligned' }, 'aligned'),
    h('option', { value: 'mirrored' }, 'mirrored'),
    h('option', { value: 'free' }, 'free'),
  );
  const play = h('button', { type: 'button', 'data-testid': 'path-play' }, 'Pause');
  const clear = h('button', { type: 'button', 'data-testid': 'path-clear' }, 'Clear');
  const scrub = h('input', {
    type: 'range',
    min: 0,
    max: 1,
    step: 'any',
    value: 0,
    'aria-label': 'progress along the path',
    'data-testid': 'path-scrub',
  });
  const code = h('pre', { class: 'code', 'data-testid': 'path-code' });
  const info = h('p', { class: 'hint', 'data-testid': 'path-info' });

  const curve = s('path', { class: 'curve path-curve', 'data-testid': 'path-curve' });
  const frameLayer = s('g', { class: 'frames' });
  const handleLayer = s('g', { class: 'path-handles' });
  const knotLayer = s('g');
  const speedMarker = s('circle', {
    r: 8,
    class: 'marker speed',
    'data-testid': 'path-marker-speed',
  });
  const tMarker = s('circle', { r: 6, class: 'marker raw', 'data-testid': 'path-marker-t' });
  const speedHeading = s('line', { class: 'heading' });
  const canvas = s(
    'svg',
    {
      class: 'path-canvas',
      viewBox: `0 0 ${W} ${H}`,
      width: W,
      height: H,
      'data-testid': 'path-canvas',
    },
    s('rect', { x: 0, y: 0, width: W, height: H, class: 'path-bg' }),
    frameLayer,
    curve,
    handleLayer,
    knotLayer,
    tMarker,
    speedHeading,
    speedMarker,
  );

  const panel = h(
    'section',
    { class: 'panel wide paths', 'data-testid': 'paths' },
    h('h2', {}, 'Paths'),
    h(
      'div',
      { class: 'controls' },
      labelled('spline', kind),
      h('span', { class: 'alpha-field' }, labelled('α', alpha), alphaText),
      h('span', { class: 'mode-field', hidden: true }, labelled('handles', mode)),
      play,
      scrub,
      clear,
    ),
    h('div', { class: 'paths-layout' }, canvas, code),
    h(
      'p',
      { class: 'hint' },
      'Click to add a point; drag points (and, hand-edited, handles). ',
      h('span', { class: 'legend speed' }, '● constant speed'),
      ' ',
      h('span', { class: 'legend raw' }, '● raw t'),
      ' · frames every 1/24 of the length.',
    ),
    info,
  );

  let points: Point2[] = [];
  let hand: BezierPath<Point2> | undefined;
  let current: BezierPath<Point2> | undefined;
  let tweens: Tween[] = [];
  let playing = true;

  const currentKind = () => kind.value as Kind;

  function build(): BezierPath<Point2> | undefined {
    if (points.length < 2) return undefined;
    switch (currentKind()) {
      case 'catmull-rom':
        return catmullRom(points, { alpha: alpha.valueAsNumber });
      case 'natural':
        return naturalSpline(points);
      case 'hand':
        return hand;
    }
  }

  /** The hand-edited path: every knot in the chosen mode, starting from the Catmull–Rom shape. */
  function toHand(base: BezierPath<Point2>): BezierPath<Point2> {
    let p = path(base.segments, { modes: 'free' });
    const m = mode.value as HandleMode;
    for (let k = 0; k < p.modes.length; k++) p = setMode(p, k, m);
    return p;
  }

  function exportCode(p: BezierPath<Point2> | undefined): string {
    const k = currentKind();
    const lines: string[] = [];
    if (!p) return '// click at least two points';
    if (k === 'hand') {
      lines.push("import { path } from 'casteljau/bezier';");
      lines.push(TWEEN_IMPORT, '');
      lines.push('const curve = path(');
      lines.push('  [');
      for (const seg of p.segments) lines.push(`    [${seg.map(fmt).join(', ')}],`);
      lines.push('  ],');
      lines.push(
        `  { modes: ${JSON.stringify(p.modes).replaceAll('"', "'").replaceAll(',', ', ')} },`,
      );
      lines.push(');');
    } else {
      lines.push(
        `import { ${k === 'natural' ? 'naturalSpline' : 'catmullRom'} } from 'casteljau/bezier';`,
      );
      lines.push(TWEEN_IMPORT, '');
      lines.push('const points = [');
      for (const q of points) lines.push(`  ${fmt(q)},`);
      lines.push('];');
      lines.push(
        k === 'natural'
          ? 'const curve = naturalSpline(points);'
          : `const curve = catmullRom(points, { alpha: ${alpha.valueAsNumber} });`,
      );
    }
    lines.push(
      '',
      '// constant speed along the curve, turning with it (sprite: any { x, y, rotate } object)',
      'const scheduler = new Scheduler({ clock: rafClock() });',
      'const sprite = { x: 0, y: 0, rotate: 0 };',
      'scheduler.play(',
      `  followPath(sprite, curve, { duration: ${LOOP}, iterations: Infinity }, { rotate: 'auto' }),`,
      ');',
    );
    return lines.join('\n');
  }

  function drawKnots(p: BezierPath<Point2> | undefined): void {
    knotLayer.replaceChildren(
      ...points.map((q, i) =>
        s('circle', {
          cx: q.x,
          cy: q.y,
          r: 7,
          class: 'knot',
          'data-knot': i,
          'data-testid': `path-knot-${i}`,
        }),
      ),
    );
    handleLayer.replaceChildren();
    if (!p || currentKind() !== 'hand') return;
    p.segments.forEach((seg, i) => {
      const [a, b, c, d] = seg;
      handleLayer.append(
        s('line', { x1: a.x, y1: a.y, x2: b.x, y2: b.y, class: 'arm' }),
        s('line', { x1: d.x, y1: d.y, x2: c.x, y2: c.y, class: 'arm' }),
        s('circle', {
          cx: b.x,
          cy: b.y,
          r: 5,
          class: 'path-handle',
          'data-knot': i,
          'data-side': 'out',
        }),
        s('circle', {
          cx: c.x,
          cy: c.y,
          r: 5,
          class: 'path-handle',
          'data-knot': i + 1,
          'data-side': 'in',
        }),
      );
    });
  }

  function progressNow(): number {
    const t = tweens[0]?.currentTime ?? 0;
    return (((t % LOOP) + LOOP) % LOOP) / LOOP;
  }

  function animateMarkers(p: BezierPath<Point2> | undefined, at: number): void {
    for (const tween of tweens) tween.cancel();
    tweens = [];
    speedMarker.style.display = p ? '' : 'none';
    tMarker.style.display = p ? '' : 'none';
    speedHeading.style.display = p ? '' : 'none';
    if (!p) return;
    const timing = { duration: LOOP, iterations: Number.POSITIVE_INFINITY };
    const bySpeed = followPath(
      (sample) => {
        const { x, y } = sample.point;
        attr(speedMarker, { cx: x, cy: y });
        attr(speedHeading, {
          x1: x,
          y1: y,
          x2: x + 18 * sample.tangent.x,
          y2: y + 18 * sample.tangent.y,
        });
        if (document.activeElement !== scrub) scrub.value = String(progressNow());
      },
      p,
      timing,
    );
    const byT = followPath(
      (sample) => attr(tMarker, { cx: sample.point.x, cy: sample.point.y }),
      p,
      timing,
      {
        by: 'parameter',
      },
    );
    tweens = [scheduler.play(bySpeed), scheduler.play(byT)];
    for (const tween of tweens) {
      tween.pause();
      tween.currentTime = at * LOOP;
    }
    scheduler.tick(frameTime());
    if (playing) for (const tween of tweens) tween.play();
  }

  function update(keepProgress = true): void {
    current = build();
    attr(canvas, { 'data-segments': current ? JSON.stringify(current.segments) : '[]' });
    attr(curve, {
      d: current
        ? current.segments
            .map(
              (c, i) =>
                `${i === 0 ? `M${c[0].x},${c[0].y}` : ''}C${c[1].x},${c[1].y} ${c[2].x},${c[2].y} ${c[3].x},${c[3].y}`,
            )
            .join('')
        : '',
    });
    frameLayer.replaceChildren();
    if (current) {
      const f = frames(current, { count: FRAME_COUNT });
      for (const sample of f.samples) {
        const { point: q, normal: n, tangent: t } = sample;
        frameLayer.append(
          s('line', {
            x1: q.x - 9 * n.x,
            y1: q.y - 9 * n.y,
            x2: q.x + 9 * n.x,
            y2: q.y + 9 * n.y,
            class: 'normal',
          }),
          s('line', { x1: q.x, y1: q.y, x2: q.x + 9 * t.x, y2: q.y + 9 * t.y, class: 'tangent' }),
        );
      }
      info.textContent = `${current.segments.length} segments · length ${round(f.length, 2)} px`;
    } else {
      info.textContent = points.length === 1 ? 'one point: add another' : '';
    }
    drawKnots(current);
    code.textContent = exportCode(current);
    animateMarkers(current, keepProgress ? progressNow() : 0);
  }

  function addPoint(q: Point2): void {
    points = [...points, q];
    if (currentKind() === 'hand' && hand && points.length > 2) {
      // The new segment takes the Catmull–Rom shape; the join keeps the chosen mode.
      const last = catmullRom(points, { alpha: alpha.valueAsNumber }).segments.at(-1);
      if (last) {
        const modes = [...hand.modes, mode.value as HandleMode];
        const joined = path([...hand.segments, last], { modes: 'free' });
        let p: BezierPath<Point2> = { ...joined, modes };
        p = setMode(p, points.length - 2, mode.value as HandleMode);
        hand = p;
      }
    } else if (currentKind() === 'hand' && points.length === 2) {
      hand = toHand(catmullRom(points, { alpha: alpha.valueAsNumber }));
    }
    update();
  }

  // Pointer input: a press on the background adds a point; on a knot or handle, drags it.
  const toCanvas = (event: PointerEvent): Point2 => {
    const m = canvas.getScreenCTM();
    if (!m) return { x: 0, y: 0 };
    const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(m.inverse());
    return {
      x: Math.round(Math.min(W, Math.max(0, p.x))),
      y: Math.round(Math.min(H, Math.max(0, p.y))),
    };
  };
  let drag: { knot: number; side: 'knot' | 'in' | 'out' } | undefined;
  canvas.addEventListener('pointerdown', (event) => {
    const target = event.target as Element;
    const knot = target.getAttribute('data-knot');
    if (knot === null) {
      addPoint(toCanvas(event));
      return;
    }
    event.preventDefault();
    canvas.setPointerCapture(event.pointerId);
    const side = target.getAttribute('data-side');
    drag = { knot: Number(knot), side: side === 'in' || side === 'out' ? side : 'knot' };
  });
  canvas.addEventListener('pointermove', (event) => {
    if (!drag) return;
    const q = toCanvas(event);
    if (drag.side === 'knot') {
      points = points.map((p, i) => (i === drag?.knot ? q : p));
      if (hand && currentKind() === 'hand') hand = moveKnot(hand, drag.knot, q);
    } else if (hand) {
      hand = setHandle(hand, drag.knot, drag.side, q);
    }
    update();
  });
  const release = () => {
    drag = undefined;
  };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);

  kind.addEventListener('change', () => {
    const k = currentKind();
    (alpha.closest('.alpha-field') as HTMLElement).hidden = k !== 'catmull-rom';
    (mode.closest('.mode-field') as HTMLElement).hidden = k !== 'hand';
    if (k === 'hand' && points.length >= 2) {
      hand = toHand(current ?? catmullRom(points, { alpha: alpha.valueAsNumber }));
    }
    update();
  });
  alpha.addEventListener('input', () => {
    alphaText.textContent = alpha.value;
    update();
  });
  mode.addEventListener('change', () => {
    if (hand) hand = toHand(hand);
    update();
  });
  clear.addEventListener('click', () => {
    points = [];
    hand = undefined;
    update(false);
  });
  play.addEventListener('click', () => {
    playing = !playing;
    play.textContent = playing ? 'Pause' : 'Play';
    for (const tween of tweens) {
      if (playing) tween.play();
      else tween.pause();
    }
  });
  scrub.addEventListener('input', () => {
    playing = false;
    play.textContent = 'Play';
    for (const tween of tweens) {
      tween.pause();
      tween.currentTime = scrub.valueAsNumber * LOOP;
    }
    scheduler.tick(frameTime());
  });

  // A starting path, so the panel shows something.
  points = [
    { x: 60, y: 250 },
    { x: 150, y: 70 },
    { x: 330, y: 230 },
    { x: 580, y: 60 },
  ];
  queueMicrotask(() => update(false));
  return panel;
}
