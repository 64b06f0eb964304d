"""The shipped action models: which actions, babbled how, trained from which logs.

    make models   = seamless babble (each action below) + seamless train
    make test     checks `seamless train --check`: the committed C is exactly what the
                  committed logs generate

Logs and their babbling summaries live in runtime/models/data/, the generated C beside it
in runtime/models/, and runtime/models/models.json lists each model's figures (Table I).
"""
import json
from dataclasses import dataclass

from seamless.domain import soccer
from seamless.paths import MODEL_DATA as DATA_DIR, MODEL_DIR, ROOT

MANIFEST = MODEL_DIR / "models.json"


@dataclass(frozen=True)
class Babbling:
    domain: str
    action: str
    n: int
    seed: int
    robot: str = None       # soccer: the robot babbled (soccer.ROBOTS)

    @property
    def name(self):
        """The model's name: its robot's (or the domain's) and its action's."""
        return f"{self.robot or self.domain}_{self.action}"

    @property
    def log(self):
        return DATA_DIR / f"{self.name}.lcmlog"

    @property
    def summary(self):
        return DATA_DIR / f"{self.name}.json"


SHIPPED = (
    Babbling("soccer", "approachBall", 750, 1, robot="roller"),
    Babbling("soccer", "dribbleBall", 750, 2, robot="roller"),
    Babbling("arm", "reach", 1100, 3),
)

# The paper's Table I (Stulp et al. 2007): n, data-gathering time, test MAE [s].
PAPER_TABLE_I = {
    "approachBall": {"robot": "Pioneer I (simulated), goToPose", "n": 750,
                     "gathering": "1:18 h", "mae_s": 0.21},
    "dribbleBall": {"robot": "Pioneer I (simulated)", "n": 750, "gathering": "1:32 h",
                    "mae_s": 0.29},
    "reach": {"robot": "PowerCube", "n": 1100, "gathering": "0:53 h", "mae_s": 0.21},
}


def babble_all(jobs=None, progress=True, only=None, robot=None):
    """Babble the shipped models' logs; only: these actions alone; robot: this robot's alone."""
    from seamless.learn import babble
    out = []
    for b in SHIPPED:
        if (only and b.action not in only) or (robot and b.robot != robot):
            continue
        if b.domain == "arm":
            s = babble.run_arm(b.n, b.seed, b.log, progress=progress)
        else:
            s = babble.run(b.action, b.n, b.seed, b.log, jobs=jobs, progress=progress,
                           robot=b.robot)
        s.update({"domain": b.domain, "robot": b.robot, "n_requested": b.n, "seed": b.seed,
                  "log": b.log.relative_to(ROOT).as_posix()})
        b.summary.write_text(json.dumps(s, indent=2, sort_keys=True) + "\n")
        out.append(s)
    return out


def train_shipped(planned=False, only=None):
    """The shipped models trained from their committed logs: [(Babbling, ActionModel,
    execlog report, skipped rows)], in SHIPPED order. planned: also offer each soccer
    action's planned transform (features.PLANNED) to the cross-validated choice; not what
    ships (docs/refinement.md, "What the models miss"). only: these actions alone."""
    from seamless.learn import execlog, features, train
    out = []
    for b in SHIPPED:
        if only and b.action not in only:
            continue
        if not b.log.exists():
            raise RuntimeError(f"{b.log} is missing: run `make models` to babble it")
        rows, report = execlog.read([b.log], [b.action])
        params, durations = rows[b.action].arrays()
        spec = features.ACTIONS[b.action]
        m = train.train_action(params, durations,
                               features.with_planned(spec) if planned else spec,
                               source=b.log.name, robot=b.robot)
        out.append((b, m, report, dict(rows[b.action].skipped)))
    return out


def train_all(check=False, planned=False):
    """Train every shipped model from its committed log (train_shipped) and generate the C.

    Returns (figures per model, log reports, names of files that differ when check)."""
    from seamless_codegen import models as codegen
    trained, figures, reports = [], [], {}
    for b, m, report, skipped in train_shipped(planned):
        reports[b.name] = report
        trained.append(m)
        babbled = json.loads(b.summary.read_text()) if b.summary.exists() else {}
        figures.append({
            "action": b.action, "domain": b.domain, "robot": b.robot, "n": m.n,
            "gathering_wall_time_s": babbled.get("wall_time_s"),
            "gathering_jobs": babbled.get("jobs"),
            "episodes": babbled.get("episodes"),
            "test_mae_s": m.test_mae, "n_test": m.n_test, "leaves": int(m.tree.n_leaves_),
            "skipped": skipped, "data_sha256": m.data_sha256,
            "log": b.log.relative_to(ROOT).as_posix(),
        })
    files = codegen.generate(trained, soccer.ROBOTS)
    manifest = json.dumps({"models": figures}, indent=2, sort_keys=True) + "\n"
    if check:
        stale = list(codegen.differing(files, MODEL_DIR))
        if not MANIFEST.exists() or MANIFEST.read_text() != manifest:
            stale.append(MANIFEST.name)
        return figures, reports, stale
    codegen.write(files, MODEL_DIR)
    MANIFEST.write_text(manifest)
    return figures, reports, []


def manifest():
    if not MANIFEST.exists():
        raise RuntimeError(f"{MANIFEST} is missing: no model has been trained "
                           "(run `make models`)")
    return json.loads(MANIFEST.read_text())["models"]


def table(figures):
    head = (f"{'robot':<8}{'action':<14}{'n':>6}{'gathering':>12}{'test MAE':>10}"
            f"{'leaves':>8}   paper (Pioneer I, simulated): n, gathering, MAE")
    lines = [head, "-" * len(head)]
    for f in figures:
        p = PAPER_TABLE_I.get(f["action"], {})
        wall = f.get("gathering_wall_time_s")
        lines.append(f"{f.get('robot') or f['domain']:<8}{f['action']:<14}{f['n']:>6}"
                     f"{'-' if wall is None else f'{wall:.1f} s':>12}"
                     f"{f['test_mae_s']:>8.3f} s{f['leaves']:>8}   "
                     f"{p.get('n', '-')}, {p.get('gathering', '-')}, "
                     f"{p.get('mae_s', '-')} s")
    return "\n".join(lines)
