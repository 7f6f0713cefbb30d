import { execFile, spawn } from 'node:child_process';
import { promisify } from 'node:util';
import { describe, expect, it } from 'vitest';
import { commands, main } from '../src/cli';
import { cubicBezier } from '../src/easing/cubic-bezier';
import { parseEasing } from '../src/easing/parse';

function run(...argv: string[]) {
  const out: string[] = [];
  const err: string[] = [];
  const status = main(argv, { out: (l) => out.push(l), err: (l) => err.push(l) });
  return { status, out, err };
}

describe('casteljau CLI', () => {
  it('has the commands in its table', () => {
    expect(Object.keys(commands)).toEqual(['sample', 'plot', 'css', 'linear', 'fit', 'list']);
  });

  it('linear prints a linear() within --accuracy of a preset, which parses back', () => {
    const r = run('linear', 'quadIn', '--accuracy', '0.01');
    expect(r.status).toBe(0);
    expect(r.err).toEqual([]);
    expect(r.out).toHaveLength(1);
    const text = r.out[0] as string;
    expect(text.startsWith('linear(0')).toBe(true);
    const polyline = parseEasing(text);
    for (let i = 0; i <= 1000; i++) {
      const x = i / 1000;
      const error = Math.abs(polyline(x) - x * x);
      expect(error, `x=${x}: |error| ${error} > 0.01`).toBeLessThanOrEqual(0.01);
    }
  });

  it('fit prints the cubic-bezier() of a preset with its error, or exits 2 when none is close', () => {
    const r = run('fit', 'quadOut');
    expect(r.status).toBe(0);
    // quadOut is the quadratic Bézier (0,0) (0.5,1) (1,1), i.e. cubic-bezier(1/3, 2/3, 2/3, 1).
    expect(r.out[0]).toMatch(/^cubic-bezier\(0\.333, 0\.667, 0\.667, 1\) \/\* max error /);
    const bad = run('fit', 'elasticOut');
    expect(bad.status).toBe(2);
    expect(bad.err).toHaveLength(1);
    expect(bad.err[0]).toContain('no cubic-bezier() within 0.01 of elasticOut');
  });

  it('list names every preset with its formula; an unknown preset is one stderr line, status 2', () => {
    const r = run('list');
    expect(r.status).toBe(0);
    expect(r.out.some((line) => /^quadIn +formula +x²$/.test(line))).toBe(true);
    expect(r.out.some((line) => line.startsWith('bounceOut '))).toBe(true);
    const bad = run('linear', 'nope');
    expect(bad.status).toBe(2);
    expect(bad.err).toEqual([
      'casteljau linear: "nope" is neither a preset (see `casteljau list`) nor a CSS easing (parseEasing: unknown easing "nope" at position 0 in "nope")',
    ]);
  });

  it('sample prints an x/y table', () => {
    const r = run('sample', 'steps(4, jump-both)', '--n', '5');
    expect(r.status).toBe(0);
    expect(r.err).toEqual([]);
    expect(r.out).toEqual([
      'x     y',
      '0     0.2',
      '0.25  0.4',
      '0.5   0.6',
      '0.75  0.8',
      '1     1',
    ]);
    const d = run('sample', 'linear', '--n=3');
    expect(d.out).toEqual(['x    y', '0    0', '0.5  0.5', '1    1']);
    expect(run('sample', 'ease').out).toHaveLength(12); // header + 11 rows by default
  });

  it('plot draws the curve with its overshoot, axes and the 0 and 1 lines', () => {
    const r = run('plot', 'cubic-bezier(.68,-.6,.32,1.6)', '--width', '40', '--height', '12');
    expect(r.status).toBe(0);
    const [title, ...lines] = r.out;
    expect(title).toBe('cubic-bezier(0.68, -0.6, 0.32, 1.6)');
    const grid = lines.slice(0, 12);
    expect(grid.every((l) => l.includes(' |'))).toBe(true);
    const label = (l: string) => l.slice(0, l.indexOf(' |')).trim();
    const body = (l: string) => l.slice(l.indexOf(' |') + 2);
    // Overshoot above 1 and below 0: the top and bottom rows are beyond the 0/1 lines.
    const top = grid[0] as string;
    const bottom = grid[11] as string;
    expect(Number(label(top))).toBeGreaterThan(1.1);
    expect(Number(label(bottom))).toBeLessThan(-0.1);
    expect(body(top)).toContain('*');
    expect(body(bottom)).toContain('*');
    const one = grid.find((l) => label(l) === '1') as string;
    const zero = grid.find((l) => label(l) === '0') as string;
    expect(body(one)).toMatch(/^[-*]+$/);
    expect(body(zero)).toMatch(/^\*[-*]+$/); // starts at (0, 0)
    expect(lines[12]).toMatch(/^\s+\+-{40}$/);
    for (const l of grid) expect(body(l)).toHaveLength(40);
  });

  it('plot copes with outputs at ±Number.MAX_VALUE', () => {
    const r = run(
      'plot',
      'linear(calc(-infinity), calc(infinity))',
      '--width',
      '10',
      '--height',
      '5',
    );
    expect(r.status).toBe(0);
    expect(r.out[1]).toMatch(/^ 1\.79769e\+308 \|/);
    expect(r.out[5]).toMatch(/^-1\.79769e\+308 \|\*/);
  });

  it('css prints the canonical CSS', () => {
    expect(run('css', 'Ease\\2d in-out').out).toEqual(['ease-in-out']);
    expect(run('css', 'steps(3, jump-end)').out).toEqual(['steps(3)']);
    expect(run('css', 'linear(0, 0.25, 1').out).toEqual(['linear(0 0%, 0.25 50%, 1 100%)']);
  });

  it('bad input gives one line on stderr and status 2', () => {
    const cases: [string[], RegExp][] = [
      [
        ['css', 'steps(0)'],
        /^casteljau css: parseEasing: steps\(\) needs a positive integer at position 6 in "steps\(0\)"$/,
      ],
      [['sample'], /^casteljau sample: missing <easing>/],
      [
        ['sample', 'ease', '--n', '1'],
        /^casteljau sample: --n must be an integer in \[2, 100000\], got "1"$/,
      ],
      [['sample', 'ease', '--m', '3'], /^casteljau sample: unknown option --m$/],
      [['plot', 'ease', 'linear'], /^casteljau plot: expected one <easing>, got 2 arguments/],
      [['frobnicate'], /^casteljau: unknown command "frobnicate"/],
      [['toString'], /^casteljau: unknown command "toString"/],
      [[], /^casteljau: missing command/],
    ];
    for (const [argv, message] of cases) {
      const r = run(...argv);
      expect(r.status, argv.join(' ')).toBe(2);
      expect(r.out, argv.join(' ')).toEqual([]);
      expect(r.err).toHaveLength(1);
      expect(r.err[0]).toMatch(message);
    }
  });

  it('--help lists every command', () => {
    const r = run('--help');
    expect(r.status).toBe(0);
    for (const name of Object.keys(commands))
      expect(r.out.join('\n')).toContain(`casteljau ${name}`);
    expect(run('plot', '--help').out).toEqual([`usage: ${commands.plot?.usage}`]);
  });

  it('--chromium evaluates with Chromium’s arithmetic', () => {
    const text = 'cubic-bezier(0.1, 0.7, 1, 0.1)';
    const exact = cubicBezier(0.1, 0.7, 1, 0.1)(0.5);
    const chromium = cubicBezier(0.1, 0.7, 1, 0.1, { compat: 'chromium' })(0.5);
    expect(exact).not.toBe(chromium);
    expect(run('sample', text, '--n', '3').out[2]).toBe(`0.5  ${exact}`);
    expect(run('sample', text, '--n', '3', '--chromium').out[2]).toBe(`0.5  ${chromium}`);
  });

  it('runs end to end as a program (npx tsx src/cli.ts)', async () => {
    const exec = promisify(execFile);
    const ok = await exec('npx', ['tsx', 'src/cli.ts', 'css', 'steps(2, end)']);
    expect(ok.stdout).toBe('steps(2)\n');
    const bad = await exec('npx', ['tsx', 'src/cli.ts', 'css', 'nope']).catch(
      (e: { code: number; stderr: string }) => e,
    );
    expect('code' in bad ? bad.code : 0).toBe(2);
    expect(bad.stderr).toBe(
      'casteljau css: parseEasing: unknown easing "nope" at position 0 in "nope"\n',
    );
  });

  it('stops quietly when the reader closes the pipe (`| head`)', async () => {
    const child = spawn('npx', ['tsx', 'src/cli.ts', 'sample', 'ease', '--n', '100000']);
    let stderr = '';
    child.stderr.on('data', (chunk: Buffer) => {
      stderr += chunk.toString();
    });
    child.stdout.once('data', () => child.stdout.destroy());
    const status = await new Promise<number | null>((resolve) => child.on('close', resolve));
    expect(stderr).toBe('');
    expect(status).toBe(0);
  });
});
