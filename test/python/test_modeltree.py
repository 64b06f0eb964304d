"""The model-tree learner: fits, split criterion, pruning, folded smoothing, the
scikit-learn estimator API, determinism."""
import pickle

import numpy as np
import pytest
from sklearn.base import clone
from sklearn.model_selection import GridSearchCV, cross_val_score
from sklearn.tree import DecisionTreeRegressor
from sklearn.utils.estimator_checks import check_estimator

from seamless.learn.modeltree import LEAF, ModelTreeRegressor

SEED = 7


def piecewise(n, noise=0.0, seed=SEED):
    """Two linear pieces meeting nowhere: y jumps at x0 = 0.3, slopes differ."""
    rng = np.random.default_rng(seed)
    X = rng.uniform(-1, 1, (n, 3))
    y = np.where(X[:, 0] <= 0.3, 1.0 + 2.0 * X[:, 1] - X[:, 2], 4.0 - 3.0 * X[:, 0] + X[:, 2])
    return X, y + noise * rng.normal(size=n)


def mae(est, X, y):
    return float(np.mean(np.abs(est.predict(X) - y)))


def test_fits_piecewise_linear_exactly():
    X, y = piecewise(600)
    # Every distinct value a candidate: the cut falls between the two pieces exactly.
    m = ModelTreeRegressor(smoothing=0.0, n_thresholds=1000).fit(X, y)
    assert m.n_leaves_ == 2
    assert m.tree_feature_[0] == 0 and abs(m.tree_threshold_[0] - 0.3) < 0.01
    Xt, yt = piecewise(300, seed=SEED + 1)
    # Test rows between the learned threshold and 0.3 are on the wrong side: leave them out.
    far = np.abs(Xt[:, 0] - 0.3) > abs(m.tree_threshold_[0] - 0.3)
    assert np.max(np.abs(m.predict(Xt[far]) - yt[far])) < 1e-6
    assert np.allclose(m.leaf_coef_[0], [1, 0, 2, -1], atol=1e-6)


def test_linear_fit_splits_beat_variance_splits_and_cart():
    """A ramp is one linear model: linear-fit splits need no cut in it, a variance split
    (CART) keeps cutting it into steps."""
    rng = np.random.default_rng(SEED)
    X = rng.uniform(0, 10, (900, 2))
    y = np.where(X[:, 1] < 5, 2.0 * X[:, 0], 20.0 - X[:, 0]) + 0.05 * rng.normal(size=900)
    tr, te = np.arange(600), np.arange(600, 900)
    lin = ModelTreeRegressor(max_depth=2, prune=False, smoothing=0.0,
                             n_thresholds=1000).fit(X[tr], y[tr])
    var = ModelTreeRegressor(max_depth=2, prune=False, smoothing=0.0, n_thresholds=1000,
                             criterion="variance").fit(X[tr], y[tr])
    cart = DecisionTreeRegressor(max_depth=6, random_state=0).fit(X[tr], y[tr])
    e_lin, e_var, e_cart = (mae(m, X[te], y[te]) for m in (lin, var, cart))
    assert lin.tree_feature_[0] == 1                 # the cut between the two regimes
    assert e_lin < 0.1
    assert e_lin < 0.5 * e_var and e_lin < 0.2 * e_cart, (e_lin, e_var, e_cart)


def test_pruning_reduces_leaves_not_accuracy():
    X, y = piecewise(1500, noise=0.3)
    Xt, yt = piecewise(1500, noise=0.3, seed=SEED + 1)
    grown = ModelTreeRegressor(min_samples_leaf=10, prune=False, smoothing=0.0).fit(X, y)
    pruned = ModelTreeRegressor(min_samples_leaf=10, prune=True, smoothing=0.0).fit(X, y)
    assert pruned.n_leaves_ < grown.n_leaves_ / 2, (pruned.n_leaves_, grown.n_leaves_)
    assert mae(pruned, Xt, yt) <= 1.05 * mae(grown, Xt, yt)


def slow_smoothed_predict(m, x, k):
    """M5 smoothing as Quinlan states it: a leaf's prediction blended with every ancestor's
    on the way up, p' = (n p + k q) / (n + k), with each node's own (unsmoothed) model."""
    path = [0]
    while m.tree_feature_[path[-1]] != LEAF:
        i = path[-1]
        path.append(m.tree_left_[i] if x[m.tree_feature_[i]] <= m.tree_threshold_[i]
                    else m.tree_right_[i])

    def q(i):
        return m.node_coef_[i][0] + np.dot(m.node_coef_[i][1:], x)

    p = q(path[-1])
    for below, node in zip(reversed(path[1:]), reversed(path[:-1])):
        n = m.tree_n_[below]
        p = (n * p + k * q(node)) / (n + k)
    return p


@pytest.mark.parametrize("k", [15.0, 3.0])
def test_folded_smoothing_equals_explicit_smoothing(k):
    X, y = piecewise(800, noise=0.2)
    m = ModelTreeRegressor(min_samples_leaf=15, smoothing=k, prune=False).fit(X, y)
    assert m.n_leaves_ > 3
    Xt, _ = piecewise(400, seed=SEED + 2)
    slow = np.array([slow_smoothed_predict(m, x, k) for x in Xt])
    # Same blend, other order of operations: equal up to a few ulps.
    np.testing.assert_allclose(m.predict(Xt), slow, rtol=1e-12, atol=1e-12)
    # And smoothing does change predictions (the test could fail).
    unsmoothed = ModelTreeRegressor(min_samples_leaf=15, smoothing=0.0, prune=False).fit(X, y)
    assert np.max(np.abs(unsmoothed.predict(Xt) - m.predict(Xt))) > 1e-3


def test_predict_is_walk_then_ordered_dot_product():
    X, y = piecewise(500, noise=0.1)
    m = ModelTreeRegressor(min_samples_leaf=20).fit(X, y)
    leaves = m.apply(X)
    for x, leaf, got in zip(X.tolist(), leaves, m.predict(X).tolist()):
        c = m.leaf_coef_[leaf].tolist()
        acc = c[0]
        for j in range(len(x)):
            acc += c[j + 1] * x[j]
        assert acc == got


def test_estimator_api():
    X, y = piecewise(400, noise=0.1)
    m = ModelTreeRegressor(min_samples_leaf=15, smoothing=5.0)
    assert m.get_params()["min_samples_leaf"] == 15
    c = clone(m).set_params(min_samples_leaf=30, prune=False)
    assert c.get_params()["min_samples_leaf"] == 30 and m.min_samples_leaf == 15
    scores = cross_val_score(m, X, y, cv=3, scoring="neg_mean_absolute_error")
    assert scores.shape == (3,) and np.all(scores < 0) and np.all(scores > -0.5)
    gs = GridSearchCV(ModelTreeRegressor(), {"min_samples_leaf": [5, 40],
                                            "smoothing": [0.0, 15.0]}, cv=3,
                      scoring="neg_mean_absolute_error").fit(X, y)
    assert gs.best_params_["min_samples_leaf"] in (5, 40)
    assert gs.best_estimator_.n_leaves_ >= 1
    fitted = m.fit(X, y)
    assert fitted is m
    again = pickle.loads(pickle.dumps(m))
    assert np.array_equal(again.predict(X), m.predict(X))


@pytest.mark.filterwarnings("ignore::sklearn.exceptions.SkipTestWarning")
def test_sklearn_estimator_checks():
    # Two checks skip for want of pandas / SCIPY_ARRAY_API; every other one must pass.
    results = check_estimator(ModelTreeRegressor(), on_fail=None)
    failed = [(r["check_name"], str(r["exception"])[:200]) for r in results
              if r["status"] == "failed"]
    assert not failed
    assert sum(r["status"] == "passed" for r in results) >= 45


def test_deterministic():
    X, y = piecewise(700, noise=0.2)
    a = ModelTreeRegressor().fit(X, y)
    b = ModelTreeRegressor().fit(X.copy(), y.copy())
    for name in ("tree_feature_", "tree_threshold_", "tree_left_", "tree_right_",
                 "leaf_coef_", "domain_min_", "domain_max_"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name


def test_tree_arrays_are_preorder():
    X, y = piecewise(700, noise=0.2)
    m = ModelTreeRegressor(min_samples_leaf=10, prune=False).fit(X, y)
    inner = m.tree_feature_ != LEAF
    idx = np.arange(len(m.tree_feature_))
    assert np.all(m.tree_left_[inner] > idx[inner]) and np.all(m.tree_right_[inner] > idx[inner])
    assert m.tree_leaf_[~inner].tolist() == list(range(m.n_leaves_))
    assert len(m.tree_feature_) == 2 * m.n_leaves_ - 1
    assert np.array_equal(m.domain_min_, X.min(axis=0))


@pytest.mark.parametrize("bad", [dict(min_samples_leaf=0), dict(n_thresholds=0),
                                 dict(max_depth=-1), dict(smoothing=-1.0),
                                 dict(alpha=float("nan")), dict(criterion="gini"),
                                 dict(min_samples_leaf=2.5)])
def test_bad_parameters_refused(bad):
    X, y = piecewise(50)
    with pytest.raises(ValueError):
        ModelTreeRegressor(**bad).fit(X, y)


def test_tiny_and_degenerate_data():
    X = np.ones((5, 2))
    y = np.arange(5.0)
    m = ModelTreeRegressor().fit(X, y)  # a constant feature, fewer rows than a leaf needs
    assert m.n_leaves_ == 1 and np.allclose(m.predict(X), 2.0)
    m = ModelTreeRegressor(alpha=0.0, min_samples_leaf=1).fit(np.eye(3), [1.0, 2.0, 3.0])
    assert np.all(np.isfinite(m.predict(np.eye(3))))
