#!/usr/bin/env python3
"""Mutation campaign: feeds `gvins run` many mutated copies of one dataset folder and sorts the outcomes.

    tools/mutation_campaign.py --gvins build/release/tools/gvins --dataset DIR --out DIR
                               [--runs N] [--seed S] [--jobs J] [--timeout S] [--bound-factor F] [--bound-m M]

Each mutant is the clean dataset with one to three mutations of its text files (imu.txt, gnss.pos,
odometer.txt, sensors.yaml): lines deleted, duplicated, swapped or garbled, a field replaced by a hostile value
(0, 1e20, -9.7e44, 1e-310, nan, inf, text, ...), stamps shifted, jittered or glitched, the file truncated, a byte
flipped, CR or CRLF line endings, a UTF-8 BOM. truth.txt is never mutated: every run is scored against it.

Outcomes, per mutant:
  crash      killed by a signal (abort, segfault, out of memory under the address-space limit)
  timeout    still running after --timeout seconds
  refused    exit 2 with a reason on stderr (a clear error: the right answer for bad input)
  ok         exit 0 and ATE within the bound: max(F * clean ATE, clean ATE + M)
  flagged    exit 0, ATE beyond the bound, and the summary lists anomalies (the run says it met faults)
  silent     exit 0, ATE beyond the bound and "anomalies: none": a wrong answer nobody was told about
  bad_output exit 0 but `gvins eval` rejects the trajectory
  other      any other exit code
The aim is zero crash, timeout, silent and bad_output. Writes OUT/results.tsv (one line per mutant: index,
outcome, exit code, ATE, wall seconds, mutations, first line of stderr) and OUT/summary.txt; keeps the
mutated dataset and the logs of every mutant that is not ok, refused or flagged, for reproduction.
Only the Python standard library is used.
"""

import argparse
import concurrent.futures
import json
import os
import random
import resource
import shutil
import subprocess
import sys
import time

MUTABLE_FILES = ["imu.txt", "gnss.pos", "odometer.txt", "sensors.yaml"]
HOSTILE_VALUES = ["0", "-0", "1", "-1", "2", "10", "1000", "1e20", "-9.7e44", "1e300", "-1e300", "1e-10", "1e-20",
                  "1e-310", "nan", "inf", "-inf", "", "abc", "0x10", "9223372036854775808", "1e", "--1", "0.000001"]
ADDRESS_SPACE_LIMIT = 6 << 30  # bytes: a runaway allocation becomes std::bad_alloc (a crash), not a frozen machine


def data_line_indices(lines):
    return [i for i, line in enumerate(lines) if line.strip() and not line.lstrip().startswith(("#", "%"))]


def split_fields(line):
    return line.replace(",", " ").split()


def replace_field(rng, line, value):
    fields = split_fields(line)
    if not fields:
        return line
    fields[rng.randrange(len(fields))] = value
    return " ".join(fields)


def map_stamps(lines, change):
    """Applies change(stamp) to the first field of every data line that has a numeric one."""
    out = []
    for line in lines:
        fields = line.split()
        if fields and not line.lstrip().startswith(("#", "%")):
            try:
                fields[0] = "%.6f" % change(float(fields[0]))
                line = " ".join(fields)
            except ValueError:
                pass
        out.append(line)
    return out


def mutate_lines(rng, name, lines):
    """One line-level mutation of a text file; returns (lines, description)."""
    data = data_line_indices(lines)
    if not data:
        return lines, "none (no data lines)"
    kind = rng.choice(["delete", "delete_block", "duplicate", "swap", "field", "field_scale", "garbage", "shift",
                       "jitter", "glitch", "drop_column", "add_column", "empty"])
    i = rng.choice(data)
    if kind == "delete":
        return lines[:i] + lines[i + 1:], "%s: delete line %d" % (name, i + 1)
    if kind == "delete_block":
        n = rng.choice([10, 200, 1000, 5000])
        return lines[:i] + lines[i + n:], "%s: delete %d lines from %d" % (name, n, i + 1)
    if kind == "duplicate":
        return lines[:i + 1] + [lines[i]] + lines[i + 1:], "%s: duplicate line %d" % (name, i + 1)
    if kind == "swap" and i + 1 < len(lines):
        out = list(lines)
        out[i], out[i + 1] = out[i + 1], out[i]
        return out, "%s: swap lines %d and %d" % (name, i + 1, i + 2)
    if kind == "field":
        value = rng.choice(HOSTILE_VALUES)
        out = list(lines)
        out[i] = replace_field(rng, lines[i], value)
        return out, "%s: line %d field := %r" % (name, i + 1, value)
    if kind == "field_scale":
        fields = split_fields(lines[i])
        j = rng.randrange(len(fields))
        factor = rng.choice([-1.0, 0.5, 2.0, 10.0, 1e3, 1e6])
        try:
            fields[j] = repr(float(fields[j]) * factor)
        except ValueError:
            pass
        out = list(lines)
        out[i] = " ".join(fields)
        return out, "%s: line %d field %d * %g" % (name, i + 1, j + 1, factor)
    if kind == "garbage":
        junk = "".join(chr(rng.randrange(32, 127)) for _ in range(rng.randrange(1, 80)))
        return lines[:i] + [junk] + lines[i:], "%s: garbage line before %d" % (name, i + 1)
    if kind == "shift" and name != "sensors.yaml":
        offset = rng.choice([-0.000588, 0.004412, 0.5, -1.0, 3600.0, -100.0, 604800.0])
        return map_stamps(lines, lambda t: t + offset), "%s: stamps %+g s" % (name, offset)
    if kind == "jitter" and name != "sensors.yaml":
        amplitude = rng.choice([0.0002, 0.002, 0.05])
        jittered = map_stamps(lines, lambda t: t + rng.uniform(-amplitude, amplitude))
        return jittered, "%s: stamp jitter +-%g s" % (name, amplitude)
    if kind == "glitch" and name != "sensors.yaml":
        fields = lines[i].split()
        fields[0] = rng.choice(["0.000001", "1e9", "-5", "604799.999"])
        out = list(lines)
        out[i] = " ".join(fields)
        return out, "%s: line %d stamp := %s" % (name, i + 1, fields[0])
    if kind == "drop_column":
        fields = split_fields(lines[i])
        out = list(lines)
        out[i] = " ".join(fields[:-1])
        return out, "%s: line %d last column dropped" % (name, i + 1)
    if kind == "add_column":
        out = list(lines)
        out[i] = lines[i] + " " + rng.choice(["0", "1.5", "nan", "x"])
        return out, "%s: line %d extra column" % (name, i + 1)
    if kind == "empty":
        return [], "%s: emptied" % name
    return mutate_lines(rng, name, lines)


def mutate_bytes(rng, name, data):
    """One byte-level mutation; returns (bytes, description)."""
    kind = rng.choice(["truncate", "flip", "crlf", "cr", "bom"])
    if kind == "truncate" and data:
        n = rng.randrange(len(data))
        return data[:n], "%s: truncated at byte %d" % (name, n)
    if kind == "flip" and data:
        n = rng.randrange(len(data))
        return data[:n] + bytes([rng.randrange(256)]) + data[n + 1:], "%s: byte %d replaced" % (name, n)
    if kind == "crlf":
        return data.replace(b"\n", b"\r\n"), "%s: CRLF line endings" % name
    if kind == "cr":
        return data.replace(b"\n", b"\r"), "%s: CR line endings" % name
    return b"\xef\xbb\xbf" + data, "%s: UTF-8 BOM" % name


def make_mutant(clean, target, rng):
    """Copies the clean dataset to `target` with one to three mutations; returns their descriptions."""
    os.makedirs(target)
    for entry in os.listdir(clean):
        source = os.path.join(clean, entry)
        if os.path.isdir(source):
            os.symlink(os.path.abspath(source), os.path.join(target, entry))
        elif entry not in MUTABLE_FILES:
            os.symlink(os.path.abspath(source), os.path.join(target, entry))
    contents = {}
    for name in MUTABLE_FILES:
        path = os.path.join(clean, name)
        if os.path.exists(path):
            with open(path, "rb") as f:
                contents[name] = f.read()
    described = []
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        name = rng.choice(sorted(contents))
        if rng.random() < 0.75:
            lines = contents[name].decode("utf-8", errors="surrogateescape").split("\n")
            trailing = lines and lines[-1] == ""
            lines = lines[:-1] if trailing else lines
            lines, what = mutate_lines(rng, name, lines)
            text = "\n".join(lines) + ("\n" if trailing and lines else "")
            contents[name] = text.encode("utf-8", errors="surrogateescape")
        else:
            contents[name], what = mutate_bytes(rng, name, contents[name])
        described.append(what)
    for name, data in contents.items():
        with open(os.path.join(target, name), "wb") as f:
            f.write(data)
    return described


def limit_resources():
    resource.setrlimit(resource.RLIMIT_AS, (ADDRESS_SPACE_LIMIT, ADDRESS_SPACE_LIMIT))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def run(command, timeout):
    start = time.monotonic()
    try:
        p = subprocess.run(command, capture_output=True, text=True, errors="replace", timeout=timeout,
                           preexec_fn=limit_resources)
        return p.returncode, p.stdout, p.stderr, time.monotonic() - start
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        err = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
        return None, out, err, time.monotonic() - start


def evaluate(gvins, truth, trajectory):
    """ATE (m) and max horizontal error of a trajectory, or None when gvins eval rejects it."""
    code, out, err, _ = run([gvins, "eval", "--truth", truth, "--est", trajectory, "--json"], 120)
    if code != 0:
        return None, err.strip().splitlines()[:1]
    return json.loads(out), []


def score(metrics):
    """ATE RMSE (m), no alignment (the GNSS-fused output is in the truth frame)."""
    return metrics["ate_m"]["rmse"]


def run_dataset(gvins, dataset, out_dir, truth, timeout):
    """Runs gvins on a dataset folder: (exit code, ATE or None, anomalies line, stderr first line, seconds)."""
    code, out, err, seconds = run([gvins, "run", "--dataset", dataset, "--out", out_dir], timeout)
    anomalies = next((line.strip() for line in out.splitlines() if line.strip().startswith("anomalies:")), "")
    first_err = err.strip().splitlines()[0] if err.strip() else ""
    ate = None
    eval_error = ""
    if code == 0:
        metrics, eval_err = evaluate(gvins, truth, os.path.join(out_dir, "trajectory.txt"))
        if metrics is None:
            eval_error = eval_err[0] if eval_err else "eval failed"
        else:
            ate = score(metrics)
    return code, ate, anomalies, first_err or eval_error, seconds, out, err


def classify(code, ate, anomalies, bound):
    if code is None:
        return "timeout"
    if code < 0:
        return "crash"
    if code == 2:
        return "refused"
    if code != 0:
        return "other"
    if ate is None:
        return "bad_output"
    if ate <= bound:
        return "ok"
    return "flagged" if anomalies and anomalies != "anomalies: none" else "silent"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--gvins", required=True)
    parser.add_argument("--dataset", required=True, help="clean dataset folder (with truth.txt)")
    parser.add_argument("--out", required=True)
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=120.0)
    parser.add_argument("--bound-factor", type=float, default=3.0)
    parser.add_argument("--bound-m", type=float, default=0.5)
    args = parser.parse_args()

    gvins = os.path.abspath(args.gvins)
    truth = os.path.abspath(os.path.join(args.dataset, "truth.txt"))
    os.makedirs(args.out, exist_ok=True)
    code, clean_ate, anomalies, err, seconds, _, _ = run_dataset(gvins, args.dataset, os.path.join(args.out, "clean"),
                                                                truth, args.timeout)
    if code != 0 or clean_ate is None:
        sys.exit("clean run failed (exit %s): %s" % (code, err))
    bound = max(args.bound_factor * clean_ate, clean_ate + args.bound_m)
    print("clean run: ATE %.4f m, %s, %.1f s; bound %.3f m" % (clean_ate, anomalies, seconds, bound), flush=True)

    def one(index):
        rng = random.Random(args.seed * 1000003 + index)
        work = os.path.join(args.out, "m%05d" % index)
        shutil.rmtree(work, ignore_errors=True)
        mutations = make_mutant(args.dataset, os.path.join(work, "data"), rng)
        code, ate, anomalies, err, seconds, out, err_all = run_dataset(gvins, os.path.join(work, "data"),
                                                                       os.path.join(work, "out"), truth, args.timeout)
        outcome = classify(code, ate, anomalies, bound)
        if outcome in ("ok", "refused", "flagged"):
            shutil.rmtree(work, ignore_errors=True)
        else:
            with open(os.path.join(work, "stdout.txt"), "w") as f:
                f.write(out)
            with open(os.path.join(work, "stderr.txt"), "w") as f:
                f.write(err_all)
        return index, outcome, code, ate, seconds, mutations, err, anomalies

    counts = {}
    rows = []
    # One line per mutant as it finishes, so that an interrupted campaign keeps what it measured.
    with open(os.path.join(args.out, "results.tsv"), "w") as table, \
            concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        table.write("index\toutcome\texit\tate_m\tseconds\tmutations\tstderr\tanomalies\n")
        for n, result in enumerate(pool.map(one, range(args.runs)), 1):
            index, outcome, code, ate, seconds, mutations, err, anomalies = result
            counts[outcome] = counts.get(outcome, 0) + 1
            rows.append(result)
            ate_text = "" if ate is None else "%.4f" % ate
            table.write("%d\t%s\t%s\t%s\t%.2f\t%s\t%s\t%s\n" % (index, outcome, code, ate_text, seconds,
                                                               "; ".join(mutations), err, anomalies))
            table.flush()
            if outcome not in ("ok", "refused", "flagged"):
                print("m%05d %s exit %s ATE %s: %s | %s" % (index, outcome, code, ate, "; ".join(mutations), err),
                      flush=True)
            if n % 50 == 0:
                print("%d/%d: %s" % (n, args.runs, counts), flush=True)
    ok_ates = sorted(r[3] for r in rows if r[1] in ("ok", "flagged") and r[3] is not None)
    summary = ["clean ATE %.4f m; bound %.3f m; %d mutants (seed %d)" % (clean_ate, bound, args.runs, args.seed)]
    summary += ["%-10s %d" % (k, counts.get(k, 0))
                for k in ["ok", "refused", "flagged", "silent", "crash", "timeout", "bad_output", "other"]]
    if ok_ates:
        summary.append("exit-0 ATE median %.4f m, max %.4f m" % (ok_ates[len(ok_ates) // 2], ok_ates[-1]))
    summary.append("run seconds median %.2f" % sorted(r[4] for r in rows)[len(rows) // 2])
    with open(os.path.join(args.out, "summary.txt"), "w") as f:
        f.write("\n".join(summary) + "\n")
    print("\n".join(summary))
    bad = sum(counts.get(k, 0) for k in ["silent", "crash", "timeout", "bad_output", "other"])
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
