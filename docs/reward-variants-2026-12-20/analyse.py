#!/usr/bin/env python3
"""Reward variants x 3 seeds: per configuration and N, W-D-L per seed, pooled win rate (Wilson 95 %),
mean goal difference, paired sign test against N = 0 (same game seeds), choices from table1.md."""
import csv, math, os, re, sys
from math import comb

ROOT = os.path.dirname(os.path.abspath(__file__))
N0_FROM = 'territory'  # every configuration's N = 0 games are the same games (weights 0, same seeds)
CONFIGS = ['territory', 'goal']  # the variants run on 2026-12-20
SEEDS = [1, 2, 3]

def games(config, seed, n):
    c = N0_FROM if n == 0 else config
    path = f'{ROOT}/{c}/seed_{seed}/eval_{n}.csv'
    if not os.path.exists(path): return None
    rows = {}
    for r in csv.DictReader(open(path)):
        ours = int(r['left_score']) if r['evaluated_side'] == 'left' else int(r['right_score'])
        theirs = int(r['right_score']) if r['evaluated_side'] == 'left' else int(r['left_score'])
        rows[int(r['game'])] = (ours, theirs)
    return rows

def wilson(k, n, z=1.96):
    if n == 0: return (0, 0)
    p = k / n; d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d; h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return (c - h, c + h)

def sign_test(better, worse):
    n = better + worse
    if n == 0: return 1.0
    k = min(better, worse)
    return min(1.0, 2 * sum(comb(n, i) for i in range(k + 1)) / 2 ** n)

def choices(config, seed, n):
    c = N0_FROM if n == 0 else config
    path = f'{ROOT}/{c}/seed_{seed}/table1.md'
    if not os.path.exists(path): return None
    for line in open(path):
        m = re.match(r'\| (\d+) \| 30 \| ([\d.]+) \| (\d+) % \| (\d+) % \| (\d+) % \| (-?[\d.]+) \|', line)
        if m and int(m.group(1)) == n:
            return dict(dribbles=int(m.group(3)), forward=int(m.group(4)), keeper=int(m.group(5)), advance=float(m.group(6)))
    return None

def weights(config, seed, n=50):
    path = f'{ROOT}/{config}/seed_{seed}/table1.md'
    if not os.path.exists(path): return None
    ws = []
    for line in open(path):
        m = re.match(r'\| %d \| (\d) \| (-?[\d.]+) \| (-?[\d.]+) \| (-?[\d.]+) \| (-?[\d.]+) \| (-?[\d.]+) \|' % n, line)
        if m: ws.append([float(m.group(i)) for i in range(2, 7)])
    if not ws: return None
    return [sum(w[i] for w in ws) / len(ws) for i in range(5)]

def wdl(rows):
    w = sum(1 for a, b in rows.values() if a > b); d = sum(1 for a, b in rows.values() if a == b)
    return w, d, len(rows) - w - d

out = []
out.append('| reward | N | W-D-L seed 1 / 2 / 3 | pooled W-D-L | pooled win rate [95 %] | spread of win rate | mean goal diff. | vs N = 0: better-worse-tied | sign test p | passes forward | to the goalkeeper | mean pass advance [m] |')
out.append('|---|---|---|---|---|---|---|---|---|---|---|---|')
for config in ['(all)'] + CONFIGS:
    for n in ([0] if config == '(all)' else [10, 50]):
        per = []; pooled = {}; better = worse = tied = 0; ch = []
        complete = True
        for s in SEEDS:
            rows = games(config if config != '(all)' else N0_FROM, s, n)
            base = games(N0_FROM, s, 0)
            if rows is None or len(rows) < 30: complete = False; per.append('-'); continue
            per.append('%d-%d-%d' % wdl(rows))
            for g, r in rows.items(): pooled[(s, g)] = r
            if n != 0:
                for g, (a, b) in rows.items():
                    d1 = a - b; d0 = base[g][0] - base[g][1]
                    better += d1 > d0; worse += d1 < d0; tied += d1 == d0
            c = choices(config if config != '(all)' else N0_FROM, s, n)
            if c: ch.append(c)
        if not pooled: continue
        w, d, l = wdl(pooled); total = w + d + l
        lo, hi = wilson(w, total)
        rates = [int(p.split('-')[0]) / 30 for p in per if p != '-']
        spread = '%.2f-%.2f' % (min(rates), max(rates)) if rates else '-'
        gd = sum(a - b for a, b in pooled.values()) / total
        vs = '(baseline)' if n == 0 else '%d-%d-%d' % (better, worse, tied)
        p = '' if n == 0 else '%.3f' % sign_test(better, worse)
        f = lambda k: ('%d %%' % round(sum(c[k] for c in ch) / len(ch))) if ch else '-'
        adv = ('%.1f' % (sum(c['advance'] for c in ch) / len(ch))) if ch else '-'
        name = 'random passing (N = 0)' if config == '(all)' else config
        out.append(f'| {name}{"" if complete else " (incomplete)"} | {n} | {" / ".join(per)} | {w}-{d}-{l} | {w/total:.2f} [{lo:.2f}, {hi:.2f}] | {spread} | {gd:+.2f} | {vs} | {p} | {f("forward")} | {f("keeper")} | {adv} |')
print('\n'.join(out))
print()
print('| reward | seed | w1..w5 at N = 50 (mean of the four midfielders) |')
print('|---|---|---|')
for config in CONFIGS:
    for s in SEEDS:
        w = weights(config, s)
        if w: print(f'| {config} | {s} | ' + ', '.join('%.2f' % x for x in w) + ' |')
