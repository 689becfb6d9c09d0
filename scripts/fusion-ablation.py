#!/usr/bin/env python3
"""Which channels of the fused distance pay their way (docs/RESULTS.md).

    python3 scripts/fusion-ablation.py BANK.yml.gz TEMPLATE_DISTANCES.csv MANIFEST.csv MEMBERS [MATCHING_DISTANCES.csv]

BANK: a bank built (mode all) from MANIFEST, whose first MEMBERS rows are
the reference set and the rest queries (e.g. the shared SHREC set followed
by TOSCA poses and libcgal-demo meshes); TEMPLATE_DISTANCES: `isc
evaluate-retrieval MANIFEST --bank BANK --by template --distances`;
MATCHING_DISTANCES, if given: the same with `--by matching` (a bank built
with --points), a fourth channel; then also 50 random half splits of the
members (6 of each class's 12 as the bank, its scales measured among
them, the other 6 as unseen queries), template against matching fusion.
Recomputes the Shape-DNA and shell-harmonics distances from the bank's global
descriptors and, for each subset of channels, the fused distance as isc
defines it (each channel over the two shapes' 7th-neighbour scales among the
members, summed): the members' leave-one-out nearest-neighbour rate, and the
queries' nearest member. Needs NumPy (Debian: python3-numpy).
"""
import csv
import gzip
import re
import sys
from itertools import combinations

import numpy as np

bank, template_csv, manifest, members = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
matching_csv = sys.argv[5] if len(sys.argv) > 5 else None
text = gzip.open(bank, "rt").read()
found = re.findall(r'source: "([^"]+)"\s*\n\s*matrix:.*?shape_dna: \[(.*?)\]\s*harmonics: \[(.*?)\]', text, re.S)
rows = list(csv.reader(open(template_csv)))
files = rows[0][1:]
channels = {"template": np.array([[float(x) for x in r[1:]] for r in rows[1:]])}
label = {r[0]: r[1] for r in list(csv.reader(open(manifest)))[1:]}
where = {f[0]: i for i, f in enumerate(found)}


def values(k):
    return np.array([[float(x) for x in found[where[f]][k].replace(",", " ").split()] for f in files])


dna = values(1)
channels["shape-dna"] = np.linalg.norm(dna[:, None] - dna[None], axis=2)
harmonics = values(2)
channels["harmonics"] = np.linalg.norm(harmonics[:, None] - harmonics[None], axis=2)
if matching_csv:
    rows = list(csv.reader(open(matching_csv)))
    order = [rows[0][1:].index(f) for f in files]
    m = np.array([[float(x) for x in r[1:]] for r in rows[1:]])
    channels["matching"] = m[np.ix_(order, order)]
labels = np.array([label[f] for f in files])


def fused(names, k=7):
    total = 0.0
    for name in names:
        d = channels[name][:, :members].copy()
        own = d[:members].copy()
        np.fill_diagonal(own, np.inf)
        member_scale = np.sort(own, 1)[:, k - 1]
        rest = d.copy()
        rest[np.arange(members), np.arange(members)] = np.inf
        scale = np.sort(rest, 1)[:, k - 1]
        total = total + d / np.sqrt(np.outer(scale, member_scale))
    return total


names = list(channels)
for r in range(1, len(names) + 1):
    for subset in combinations(names, r):
        f = fused(subset)
        f[np.arange(members), np.arange(members)] = np.inf
        guess = labels[f.argmin(1)]
        loo = (guess[:members] == labels[:members]).mean()
        queries = ", ".join(f"{files[i].split('/')[-1]}→{guess[i]}" for i in range(members, len(files)))
        right = (guess[members:] == labels[members:]).sum()
        print(f"{'+'.join(subset):24s} leave-one-out {100 * loo:5.1f}%  queries {right}/{len(files) - members}: {queries}")


def split_rate(names, bank, query, k=7):
    """The rate of the queries against a bank of `bank` members alone."""
    total = 0.0
    for name in names:
        c = channels[name][:members, :members]
        own = c[np.ix_(bank, bank)].copy()
        np.fill_diagonal(own, np.inf)
        member_scale = np.sort(own, 1)[:, k - 1]
        d = c[np.ix_(query, bank)]
        total = total + d / np.sqrt(np.outer(np.sort(d, 1)[:, k - 1], member_scale))
    return (labels[bank][total.argmin(1)] == labels[query]).mean()


if "matching" in channels:
    rng = np.random.default_rng(1)
    configs = [("template",), ("matching",), ("template", "shape-dna", "harmonics"),
               ("matching", "shape-dna", "harmonics")]
    rates = {c: [] for c in configs}
    for _ in range(50):
        bank, query = [], []
        for c in np.unique(labels[:members]):
            p = rng.permutation(np.where(labels[:members] == c)[0])
            bank += list(p[: len(p) // 2])
            query += list(p[len(p) // 2:])
        for c in configs:
            rates[c].append(split_rate(c, np.array(bank), np.array(query)))
    print("half splits (50, seed 1): bank of half of each class, the other half as unseen queries")
    for c in configs:
        r = 100 * np.array(rates[c])
        print(f"  {'+'.join(c):28s} mean {r.mean():5.1f}%  min {r.min():5.1f}  max {r.max():5.1f}")
    gain = np.array(rates[configs[3]]) - np.array(rates[configs[2]])
    print(f"  matching fusion - template fusion: {100 * gain.mean():+.1f} points on average, better in "
          f"{(gain > 0).sum()} splits, worse in {(gain < 0).sum()}")
