# SPDX-License-Identifier: GPL-2.0-only
# Copyright (c) 2026 the DUSTAGG developers (LICENSE)
"""Connected parts of a graph of n nodes given by its edges (union-find with path halving), the one definition
shared by validation/aggregates_at_rest.py, bench/workprec/scenes.py and examples/stock_comparison/run.py.
Each caller finds its own edges (pairs in contact by its own criterion); this only joins them."""


class UnionFind:
    def __init__(self, n):
        self.parent = list(range(n))

    def find(self, i):
        parent = self.parent
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    def union(self, i, j):
        """joins the parts of i and j; the smaller root index becomes the root"""
        a, b = self.find(i), self.find(j)
        if a != b:
            self.parent[max(a, b)] = min(a, b)

    def labels(self):
        """the root of each node (equal labels: the same connected part)"""
        return [self.find(i) for i in range(len(self.parent))]


def labels(n, edges):
    """the root index of each of n nodes after joining every edge (i, j) of EDGES"""
    uf = UnionFind(n)
    for i, j in edges:
        uf.union(i, j)
    return uf.labels()
