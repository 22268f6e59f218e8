#!/usr/bin/env python3
"""Markdown tables of protocol results beside the thesis's figures, for docs/learning.md.

Usage: scripts/protocol_tables.py OUT_DIR [OUT_DIR ...]
Each OUT_DIR is an `irlbench protocol ... --out OUT_DIR` folder. One table per protocol: a row per
cell with its object, area, demonstrations and variant, our strict rate (mean over training seeds),
the lowest seed, the seeds' 95 % interval, the thesis-rule rate (caught by the authorised area),
the prohibited-contact rate, the thesis's figure, and whether the cell meets it (strict mean >=
thesis). Headed by the protocol's name, its grasp count and overall rates."""
import json
import sys


def pct(x):
    return '%.0f %%' % (100.0 * x) if x is not None else '-'


def table(out_dir):
    r = json.load(open(out_dir + '/result.json'))
    m = r['metrics']
    lines = ['**%s** (`%s`): %d grasps, %s in the authorised area (strict), %s under the thesis\'s rule, %s prohibited contact.'
             % (r['protocol']['name'], out_dir, m['grasp_attempts'], pct(m['grasp_in_authorised_rate']),
                pct(m.get('caught_by_authorised_rate')), pct(m['prohibited_contact_rate'])), '',
             '| object, area | demos | variant | ours (mean) | min seed | 95 % CI | thesis\'s rule | prohibited | thesis | meets |',
             '|---|---|---|---|---|---|---|---|---|---|']
    for t in r['tables']:
        for row in t['rows']:
            lab = row['labels']
            ci = row.get('ours_ci95')
            lines.append('| %s %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |' % (
                lab.get('object', ''), lab.get('area', ''), lab.get('demos', ''), lab.get('variant', ''),
                pct(row['ours_rate']), pct(row.get('ours_min_rate')),
                ('%s-%s' % (pct(ci[0]), pct(ci[1]))) if ci else '-', pct(row.get('ours_thesis_rule_rate')),
                pct(row.get('prohibited_contact_rate')), row.get('thesis', '-'),
                'yes' if row.get('meets_thesis') else '**no**'))
    return '\n'.join(lines)


if __name__ == '__main__':
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print('\n\n'.join(table(d) for d in sys.argv[1:]))
