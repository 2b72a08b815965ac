"""Connected components of the walking-group relation (observer.dispersion.components)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from observer.dispersion import _by_first, components


@pytest.mark.parametrize("seed", range(20))
def test_components_partition_equals_scipys(seed):
    """Same partition as scipy's connected_components on random graphs (sparse, dense,
    self-loops, repeated edges, long chains), each label the smallest node of its part."""
    rng = np.random.default_rng(seed)
    for _ in range(20):
        n = int(rng.integers(1, 80))
        m = int(rng.integers(0, 2 * n))
        a, b = rng.integers(0, n, m), rng.integers(0, n, m)
        if rng.random() < 0.3:  # a long chain in random order: many hooking rounds
            perm = rng.permutation(n)
            a, b = np.r_[a, perm[:-1]], np.r_[b, perm[1:]]
        g = coo_matrix((np.ones(len(a)), (a, b)), shape=(n, n))
        _, ref = connected_components(g, directed=False)
        got = components(n, a, b)
        np.testing.assert_array_equal(_by_first(got), _by_first(ref))
        for c in np.unique(got):
            assert c == np.flatnonzero(got == c).min()


def test_components_without_edges_and_of_one_chain():
    np.testing.assert_array_equal(components(4, np.array([], int), np.array([], int)),
                                  [0, 1, 2, 3])
    np.testing.assert_array_equal(components(5, np.array([4, 3, 2]), np.array([3, 2, 1])),
                                  [0, 1, 1, 1, 1])
