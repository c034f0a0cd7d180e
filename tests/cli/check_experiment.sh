#!/usr/bin/env bash
# check_experiment.sh ODORI CONFIG OUT_DIR: the CI servo check of one
# experiment config (ctest label `experiments`). Runs
#   ODORI run CONFIG --quick --no-render --out OUT_DIR
# and asserts: the exit status matches the config's `expect` (0 pass, 1 fail;
# 2 or 3 always fail the check); for pass experiments the certificate holds
# (certificate.all_met, every limits.<joint>.<kind> ratio <= 1 + 1e-9,
# limits.collision.met), the replay logged no self-contact, and the
# max tracking error / stop threshold stays below 1 for every joint; for fail
# experiments the summary gives its reasons.
set -uo pipefail
odori=$1 config=$2 out=$3
rm -rf "$out" "$out".tmp-*
"$odori" run "$config" --quick --no-render --out "$out"
status=$?
if [ "$status" -ge 2 ]; then
  echo "check_experiment: $config: odori exited $status (bad input or internal error)" >&2
  exit 1
fi
exec /usr/bin/python3 - "$config" "$out" "$status" <<'PY'
import json, sys
config, out, status = sys.argv[1], sys.argv[2], int(sys.argv[3])
with open(f"{out}/summary.json", encoding="utf-8") as f:
    s = json.load(f)
problems = []
expect = s["expect"]
want = 0 if expect == "pass" else 1
if status != want:
    problems.append(f"exit status {status}, expect: {expect} wants {want}; reasons: {s['reasons']}")
if s["verdict"] != ("pass" if status == 0 else "fail"):
    problems.append(f"verdict {s['verdict']} disagrees with exit status {status}")
if expect == "pass":
    if not s["certificate"]["all_met"]:
        problems.append(f"certificate not met: {[v['text'] for v in s['certificate']['violations']]}")
    if not s["limits"]["collision"]["met"]:
        problems.append(f"limits.collision not met: {s['limits']['collision']}")
    if s["replay"]["contacts"]:
        problems.append(f"replay logged contacts: {s['replay']['contacts']}")
    for joint, limits in s["limits"].items():
        if joint == "collision":
            continue
        for kind, ratio in limits.items():
            if ratio is not None and ratio > 1 + 1e-9:
                problems.append(f"limits.{joint}.{kind} = {ratio} > 1")
    if not s["replay"]["completed"]:
        problems.append(f"replay stopped: {s['replay']['stop']}")
    for joint, ratio in s["replay"]["error_ratio"].items():
        if ratio is not None and not ratio < 1:
            problems.append(f"replay.error_ratio.{joint} = {ratio} >= 1")
else:
    if not s["reasons"]:
        problems.append("a fail verdict without reasons")
    if s["fit"]["solver"] in ("alm", "ipopt") and not s["certificate"]["all_met"]:
        # odori's optimizer should still certify every limit; reported, not failed
        print(f"check_experiment: {config}: warning: {s['fit']['solver']} fit not certified: {[v['text'] for v in s['certificate']['violations']]}")
worst = max((r for r in s["replay"]["error_ratio"].values() if r is not None), default=0.0)
print(f"check_experiment: {config}: verdict {s['verdict']} (expect {expect}), "
      f"max tracking error/threshold {worst:.3f}, certificate {'met' if s['certificate']['all_met'] else 'not met'}")
for p in problems:
    print(f"check_experiment: {config}: {p}", file=sys.stderr)
sys.exit(1 if problems else 0)
PY
