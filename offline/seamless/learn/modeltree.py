"""M5-style model trees: a linear model in every leaf, as a scikit-learn regressor.

scikit-learn has no model tree, so this one is built from its parts (BaseEstimator,
RegressorMixin, validate_data, Ridge/LinearRegression for the node models):

* Splits minimise the summed squared error of least-squares linear fits in the two children,
  not their variance as CART's do: an action's duration is close to linear in its features
  over large regions (distance / speed), and a variance split wastes leaves cutting such a
  region into steps. Every candidate threshold of a feature is scored from running sums of
  Z^T Z and Z^T y (Z = [1, x]) over the rows sorted by that feature, so a node costs one
  sort, one cumulative sum and one small solve per candidate. A ridge term alpha on the
  slopes keeps the normal equations solvable in small or degenerate children and matches
  the Ridge that then fits the node's model.
* M5 pruning (Quinlan 1992): bottom-up, a subtree becomes a leaf when its node's model has an
  estimated error, training MAE * (n + v) / (n - v) with v parameters, no worse than the
  subtree's (the children's estimates weighted by their sizes).
* M5 smoothing: a prediction p is blended with each ancestor's model q on the way to the
  root, p' = (n p + k q) / (n + k), n the rows of the node below. All models are linear, so
  the blend of a leaf's path is one linear model: its coefficients are folded at fit time,
  and a prediction is a walk down the tree and one dot product.

`predict` is the exported prediction: it walks `x[f] <= threshold` and adds
y = c0 + c1 x0 + c2 x1 + ... left to right in float64, the order of the C evaluator
(runtime/src/model/model.c), so the generated C reproduces it bit for bit. It is a Python
loop on purpose: numpy's dot may reorder the additions.
"""
import numbers

import numpy as np
from sklearn.base import BaseEstimator, RegressorMixin
from sklearn.linear_model import LinearRegression, Ridge
from sklearn.utils.validation import check_is_fitted, validate_data

LEAF = -1  # tree_feature_ of a leaf, = SR_MODEL_LEAF


class _Node:
    __slots__ = ("rows", "n", "coef", "sse", "mae", "feature", "threshold", "left", "right")

    def __init__(self, rows):
        self.rows = rows
        self.n = len(rows)
        self.feature = LEAF
        self.threshold = 0.0
        self.left = self.right = None

    @property
    def is_leaf(self):
        return self.feature == LEAF


class ModelTreeRegressor(RegressorMixin, BaseEstimator):
    """Model tree with linear-fit splits, M5 pruning and folded M5 smoothing.

    Parameters
    ----------
    min_samples_leaf : int, rows each child of a split must keep.
    max_depth : int or None, depth limit of the grown tree (the root has depth 0).
    smoothing : float, M5's k (15 in M5); 0 turns smoothing off.
    prune : bool, M5 pruning after growing.
    n_thresholds : int, candidate thresholds per feature and node, spread over the
        quantiles of the feature's distinct values (all of them when there are fewer).
    alpha : float, ridge penalty on the slopes of every linear fit (0: plain least squares).
    criterion : "linear" (the children's linear-fit SSE) or "variance" (their SSE about
        the mean, CART's choice; leaves still get linear models): for comparisons.

    Fitted attributes: the tree in preorder, node 0 the root (children come after their
    parent, leaves are numbered in the order met): ``tree_feature_`` (LEAF for leaves),
    ``tree_threshold_``, ``tree_left_``, ``tree_right_``, ``tree_leaf_`` (leaf number or -1),
    ``tree_n_`` (training rows), ``node_coef_`` (every node's own model, unsmoothed,
    [c0, c1..cp]); ``leaf_coef_`` (the smoothed leaf models that predict uses), ``n_leaves_``,
    ``domain_min_`` / ``domain_max_`` (per-feature range of the training rows).
    """

    # Defaults measured with python -m seamless.study.bench_models on the synthetic navigation
    # set (1000 episodes, 4 seeds): 20 rows a leaf keeps M5's (n + v) / (n - v) penalty
    # small enough that pruning costs little accuracy.
    def __init__(self, min_samples_leaf=20, max_depth=12, smoothing=15.0, prune=True,
                 n_thresholds=64, alpha=1e-6, criterion="linear"):
        self.min_samples_leaf = min_samples_leaf
        self.max_depth = max_depth
        self.smoothing = smoothing
        self.prune = prune
        self.n_thresholds = n_thresholds
        self.alpha = alpha
        self.criterion = criterion

    # ---- fitting ------------------------------------------------------------------------
    def _check_params(self):
        def integral(name, lo):
            v = getattr(self, name)
            if not isinstance(v, numbers.Integral) or isinstance(v, bool) or v < lo:
                raise ValueError(f"{name} must be an integer >= {lo}, got {v!r}")
        integral("min_samples_leaf", 1)
        integral("n_thresholds", 1)
        if self.max_depth is not None:
            integral("max_depth", 0)
        for name in ("smoothing", "alpha"):
            v = getattr(self, name)
            if not isinstance(v, numbers.Real) or not np.isfinite(v) or v < 0:
                raise ValueError(f"{name} must be a finite number >= 0, got {v!r}")
        if self.criterion not in ("linear", "variance"):
            raise ValueError(f"criterion must be 'linear' or 'variance', got {self.criterion!r}")

    def fit(self, X, y):
        self._check_params()
        X, y = validate_data(self, X, y, dtype=np.float64, y_numeric=True)
        self._X, self._y = X, y
        n, p = X.shape
        tss = float(np.sum((y - y.mean()) ** 2))
        # Below this a node's linear fit is exact for all practical purposes: stop there.
        self._sse_floor = 1e-12 * tss
        root = _Node(np.arange(n))
        self._grow(root, 0)
        if self.prune:
            self._prune(root)
        self._flatten(root, p)
        self.domain_min_ = X.min(axis=0)
        self.domain_max_ = X.max(axis=0)
        del self._X, self._y
        return self

    def _fit_node_model(self, node):
        X, y = self._X[node.rows], self._y[node.rows]
        lm = Ridge(alpha=self.alpha) if self.alpha > 0 else LinearRegression()
        lm.fit(X, y)
        node.coef = np.concatenate(([lm.intercept_], lm.coef_)).astype(np.float64)
        r = y - (node.coef[0] + X @ node.coef[1:])
        node.sse = float(r @ r)
        node.mae = float(np.mean(np.abs(r)))

    def _grow(self, node, depth):
        self._fit_node_model(node)
        if (self.max_depth is not None and depth >= self.max_depth) \
                or node.n < 2 * self.min_samples_leaf or node.sse <= self._sse_floor:
            return
        best = self._best_split(node.rows)
        # A split must lower the error the criterion measures: the node's own linear fit,
        # or for "variance" its squared error about the mean.
        y = self._y[node.rows]
        own = node.sse if self.criterion == "linear" else float(np.sum((y - y.mean()) ** 2))
        if best is None or not best[0] < own:
            return
        _, f, t = best
        go_left = self._X[node.rows, f] <= t
        node.feature, node.threshold = f, t
        node.left = _Node(node.rows[go_left])
        node.right = _Node(node.rows[~go_left])
        self._grow(node.left, depth + 1)
        self._grow(node.right, depth + 1)

    def _best_split(self, rows):
        """(sse_left + sse_right, feature, threshold) of the best candidate, or None."""
        X, y = self._X[rows], self._y[rows]
        n, p = X.shape
        msl = self.min_samples_leaf
        # Centring keeps the running sums small, so their differences stay accurate.
        q = p + 1 if self.criterion == "linear" else 1  # variance: fit constants only
        Z = np.empty((n, q))
        Z[:, 0] = 1.0
        if q > 1:
            Z[:, 1:] = X - X.mean(axis=0)
        t = y - y.mean()
        # A positive ridge makes the normal equations positive definite even in a child
        # where a feature is constant (collinear with the intercept); the floor is for
        # alpha = 0, where only the node models are plain least squares.
        ridge = np.full(q, max(float(self.alpha), 1e-10))
        ridge[0] = 0.0  # the intercept is not penalised, as in Ridge
        ridge = np.diag(ridge)
        best = None
        for f in range(p):
            order = np.argsort(X[:, f], kind="stable")
            xs = X[order, f]
            # k rows go left: k in [msl, n - msl], between two distinct values.
            k = np.arange(msl, n - msl + 1)
            k = k[xs[k - 1] < xs[k]]
            if k.size == 0:
                continue
            if k.size > self.n_thresholds:
                k = np.unique(k[np.round(np.linspace(0, k.size - 1, self.n_thresholds))
                                .astype(np.intp)])
            Zs, ts = Z[order], t[order]
            czz = np.cumsum(Zs[:, :, None] * Zs[:, None, :], axis=0)
            czy = np.cumsum(Zs * ts[:, None], axis=0)
            cyy = np.cumsum(ts * ts)
            sse = np.zeros(k.size)
            for A, b, yy in ((czz[k - 1], czy[k - 1], cyy[k - 1]),
                             (czz[-1] - czz[k - 1], czy[-1] - czy[k - 1], cyy[-1] - cyy[k - 1])):
                w = np.linalg.solve(A + ridge, b[:, :, None])[:, :, 0]
                Aw = np.einsum("mij,mj->mi", A, w)
                sse += np.maximum(yy - 2.0 * np.einsum("mi,mi->m", w, b)
                                  + np.einsum("mi,mi->m", w, Aw), 0.0)
            j = int(np.argmin(sse))  # the first of equals: deterministic
            if best is None or sse[j] < best[0]:
                lo, hi = xs[k[j] - 1], xs[k[j]]
                thr = 0.5 * (lo + hi)
                if not lo <= thr < hi:  # adjacent doubles: the midpoint rounds up to hi
                    thr = lo
                best = (float(sse[j]), f, float(thr))
        return best

    def _prune(self, node):
        """M5 pruning; returns the estimated error of what remains of the subtree."""
        v = self._X.shape[1] + 1
        # M5's penalty for a model with at least as many parameters as rows.
        factor = (node.n + v) / (node.n - v) if node.n > v else 10.0
        own = node.mae * factor
        if node.is_leaf:
            return own
        sub = (node.left.n * self._prune(node.left)
               + node.right.n * self._prune(node.right)) / node.n
        if own <= sub:
            node.feature, node.left, node.right = LEAF, None, None
            return own
        return sub

    def _flatten(self, root, p):
        feature, threshold, left, right, leaf, count, coef = [], [], [], [], [], [], []
        leaf_coef = []
        k = float(self.smoothing)

        def visit(node, path):
            i = len(feature)
            feature.append(node.feature)
            threshold.append(node.threshold if not node.is_leaf else 0.0)
            left.append(-1)
            right.append(-1)
            leaf.append(-1)
            count.append(node.n)
            coef.append(node.coef)
            if node.is_leaf:
                leaf[i] = len(leaf_coef)
                leaf_coef.append(_fold(node, path, k))
            else:
                left[i] = visit(node.left, path + [node])
                right[i] = visit(node.right, path + [node])
            return i

        visit(root, [])
        self.tree_feature_ = np.array(feature, dtype=np.int32)
        self.tree_threshold_ = np.array(threshold, dtype=np.float64)
        self.tree_left_ = np.array(left, dtype=np.int32)
        self.tree_right_ = np.array(right, dtype=np.int32)
        self.tree_leaf_ = np.array(leaf, dtype=np.int32)
        self.tree_n_ = np.array(count, dtype=np.int64)
        self.node_coef_ = np.array(coef, dtype=np.float64).reshape(len(coef), p + 1)
        self.leaf_coef_ = np.array(leaf_coef, dtype=np.float64).reshape(len(leaf_coef), p + 1)
        self.n_leaves_ = len(leaf_coef)

    # ---- prediction ---------------------------------------------------------------------
    def apply(self, X):
        """The leaf number of every row."""
        check_is_fitted(self, "leaf_coef_")
        X = validate_data(self, X, dtype=np.float64, reset=False)
        feature, threshold, left, right, leaf, _ = self._lists()
        return np.array([leaf[_descend(x, feature, threshold, left, right)]
                         for x in X.tolist()], dtype=np.int64)

    def _lists(self):
        # Python lists of Python floats: scalar arithmetic on them is plain IEEE double.
        return (self.tree_feature_.tolist(), self.tree_threshold_.tolist(),
                self.tree_left_.tolist(), self.tree_right_.tolist(),
                self.tree_leaf_.tolist(), self.leaf_coef_.tolist())

    def predict(self, X):
        """Predictions in the C evaluator's order (see the module docstring)."""
        check_is_fitted(self, "leaf_coef_")
        X = validate_data(self, X, dtype=np.float64, reset=False)
        feature, threshold, left, right, leaf, coef = self._lists()
        out = []
        for x in X.tolist():
            c = coef[leaf[_descend(x, feature, threshold, left, right)]]
            acc = c[0]
            for j, xj in enumerate(x):
                acc += c[j + 1] * xj
            out.append(acc)
        return np.array(out, dtype=np.float64)


def _descend(x, feature, threshold, left, right):
    """The node a row ends in: the compare of sr_model_tree_eval."""
    i = 0
    while feature[i] != LEAF:
        i = left[i] if x[feature[i]] <= threshold[i] else right[i]
    return i


def _fold(leaf, path, k):
    """The leaf's model with M5 smoothing along path (root first) folded in."""
    c = leaf.coef.copy()
    below = leaf
    for node in reversed(path):
        if k > 0:
            c = (below.n * c + k * node.coef) / (below.n + k)
        below = node
    return c
