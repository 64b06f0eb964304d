"""The statistics of the paper's Table II: paired comparisons of executed times, and the
share of the oracle's improvement that refinement captures."""
import numpy as np

ORACLE_MIN_GAIN = 0.005          # [s] a greedy-oracle gap below this has no share


def paired_stats(base, new):
    """Paired comparison of executed times base (e.g. greedy) and new (e.g. refined), one
    pair per episode: the Table II columns and both tests' p-values (None where a test is
    undefined: fewer than two pairs, or every difference zero)."""
    from scipy import stats
    a = np.asarray(base, dtype=float)
    b = np.asarray(new, dtype=float)
    if a.shape != b.shape or a.ndim != 1:
        raise ValueError(f"paired samples must be two equal 1-d arrays, got {a.shape}, {b.shape}")
    n = int(a.size)
    out = {"n": n}
    if n == 0:
        return dict(out, mean_base=None, mean_new=None, mean_improvement=None,
                    improvement_of_means=None, mean_difference=None, std_difference=None,
                    t_statistic=None, p_ttest=None, p_ttest_one_sided=None,
                    wilcoxon_statistic=None, p_wilcoxon=None, p_wilcoxon_one_sided=None,
                    n_better=0, n_worse=0, n_equal=0)
    diff = a - b
    improvements = diff / a
    out.update(
        mean_base=float(a.mean()), mean_new=float(b.mean()),
        std_base=float(a.std(ddof=1)) if n > 1 else 0.0,
        std_new=float(b.std(ddof=1)) if n > 1 else 0.0,
        mean_improvement=float(improvements.mean()),          # mean of (a_i - b_i) / a_i
        median_improvement=float(np.median(improvements)),
        improvement_of_means=float(1.0 - b.mean() / a.mean()),  # the paper's 1 - ts / tg
        mean_difference=float(diff.mean()),
        std_difference=float(diff.std(ddof=1)) if n > 1 else 0.0,
        n_better=int((diff > 0).sum()), n_worse=int((diff < 0).sum()),
        n_equal=int((diff == 0).sum()))
    t = tp = tp1 = w = wp = wp1 = None
    if n >= 2 and np.any(diff != 0):
        r = stats.ttest_rel(a, b)
        t, tp = float(r.statistic), float(r.pvalue)
        tp1 = float(stats.ttest_rel(a, b, alternative="greater").pvalue)
        r = stats.wilcoxon(a, b)
        w, wp = float(r.statistic), float(r.pvalue)
        wp1 = float(stats.wilcoxon(a, b, alternative="greater").pvalue)
    out.update(t_statistic=t, p_ttest=tp, p_ttest_one_sided=tp1,
               wilcoxon_statistic=w, p_wilcoxon=wp, p_wilcoxon_one_sided=wp1)
    return out


def oracle_share(greedy, refined, oracle, min_gain=ORACLE_MIN_GAIN):
    """Share of the oracle's improvement over greedy that refinement captures: per episode
    (greedy - refined) / (greedy - oracle) (None where the gap is below min_gain), and
    aggregated, sum(greedy - refined) / sum(greedy - oracle)."""
    g, r, o = (np.asarray(x, dtype=float) for x in (greedy, refined, oracle))
    gap = g - o
    per = [float((gi - ri) / gp) if gp >= min_gain else None
           for gi, ri, gp in zip(g, r, gap)]
    total_gap = float(gap.sum())
    return {
        "n": int(g.size),
        "per_episode": per,
        "aggregate": float((g - r).sum() / total_gap) if total_gap >= min_gain else None,
        "mean_of_ratios": (float(np.mean([p for p in per if p is not None]))
                           if any(p is not None for p in per) else None),
        "mean_greedy": float(g.mean()) if g.size else None,
        "mean_refined": float(r.mean()) if r.size else None,
        "mean_oracle": float(o.mean()) if o.size else None,
        "oracle_mean_improvement": float(np.mean(gap / g)) if g.size else None,
        "refined_mean_improvement": float(np.mean((g - r) / g)) if g.size else None,
    }
