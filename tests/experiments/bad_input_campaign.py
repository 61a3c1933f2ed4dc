#!/usr/bin/env python3
"""Bad-input campaign: every shipped file kind, mutated many ways, given to the command that
reads it. For every mutant: exit status 2, exactly one line on stderr starting
"coulomb: error: " and naming the file (with its line where the file has lines to name),
nothing on stdout, no file written. Mutations are seeded: the campaign is the same each run.

usage: bad_input_campaign.py COULOMB_CLI CONFIGS_DIR
"""
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

CLI, CONFIGS = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
rng = random.Random(20261216)


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def absolute_paths(text, folder):
    """file="../x" made absolute, so the mutant can live in a scratch folder."""
    return re.sub(r'file="([^"/][^"]*)"', lambda m: 'file="%s"' % os.path.normpath(os.path.join(folder, m.group(1))), text)


ROOT = re.compile(r"<([a-zA-Z][\w-]*)([^>]*?)(/?)>")
NUMBER = re.compile(r'(\s)((?!format=)[a-z_]+)="(-?\d+(?:\.\d+)?)"')


def first_root(text):
    for m in ROOT.finditer(text):
        if not m.group(0).startswith(("<?", "<!")):
            return m
    raise ValueError("no root")


def with_number(text, value):
    m = NUMBER.search(text, first_root(text).end())
    assert m, "no numeric attribute to mutate"
    return text[: m.start(3)] + value + text[m.end(3):]


def xml_mutants(text):
    root = first_root(text)
    name = root.group(1)
    body_start = root.end()
    attr = re.search(r'\s([\w-]+)="[^"]*"', text[body_start:])
    second = body_start + attr.start() if attr else None
    yield "truncated", text[: len(text) // 2]
    yield "format deleted", text[: root.start()] + re.sub(r'\sformat="[^"]*"', "", root.group(0), count=1) + text[root.end():]
    if second is not None:
        yield "attribute deleted", text[:second] + text[second + len(attr.group(0)):]
    first_attr = re.search(r'\s[\w-]+="[^"]*"', root.group(0))
    yield "attribute duplicated", text[: root.start()] + root.group(0).replace(first_attr.group(0), first_attr.group(0) * 2, 1) + text[root.end():]
    for label, value in (("NaN", "NaN"), ("Inf", "inf"), ("1e308", "1e308"), ("empty number", ""), ("hexadecimal", "0x10")):
        yield "number " + label, with_number(text, value)
    yield "unknown element", text[:body_start] + "<bogus/>" + text[body_start:]
    yield "wrong root", text[: root.start()] + "<coulomb-nonsense" + text[root.start() + 1 + len(name):]
    yield "binary garbage", bytes(rng.randrange(256) for _ in range(4096))
    yield "deep nesting", text[:body_start] + "<a>" * 100000 + "</a>" * 100000 + text[body_start:]
    laughs = '<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY a "aaaaaaaaaa">' + "".join(
        '<!ENTITY %s "%s">' % (chr(98 + i), ("&%s;" % chr(97 + i)) * 10) for i in range(9)) + "]>\n"
    yield "entity expansion", laughs + text[root.start(): root.end()].replace(">", ">&j;", 1) + text[root.end():]


def log_mutants(text):
    lines = text.splitlines(keepends=True)
    yield "truncated", text[: len(text) // 2]
    yield "header only broken", lines[0][: len(lines[0]) // 2] + "\n" + "".join(lines[1:])
    yield "NaN in a frame", lines[0] + lines[1].replace('"t":', '"t":NaN,"x":', 1) + "".join(lines[2:])
    yield "empty ball", lines[0] + re.sub(r'"ball":\[[^\]]*\]', '"ball":[]', lines[1], count=1) + "".join(lines[2:])
    yield "binary garbage", bytes(rng.randrange(256) for _ in range(4096))
    yield "deep nesting", lines[0] + "[" * 100000 + "]" * 100000 + "\n" + "".join(lines[1:])
    yield "wrong format version", lines[0].replace('"coulomb_replay":1', '"coulomb_replay":99', 1) + "".join(lines[1:])


def write(path, content):
    with open(path, "wb") as f:
        f.write(content if isinstance(content, bytes) else content.encode("utf-8"))


failures, count = [], 0


def check(kind, label, argv, scratch, mutant, has_lines=True):
    global count
    count += 1
    before = set(os.listdir(scratch))
    try:
        p = subprocess.run(argv, cwd=scratch, capture_output=True, timeout=60)
    except subprocess.TimeoutExpired:
        failures.append("%s / %s: hung" % (kind, label))
        return
    err = p.stderr.decode("utf-8", "replace")
    lines = err.splitlines()
    problems = []
    if p.returncode != 2:
        problems.append("exit %d" % p.returncode)
    if p.stdout:
        problems.append("stdout: %r" % p.stdout[:80])
    if len(lines) != 1 or not lines[0].startswith("coulomb: error: "):
        problems.append("stderr: %r" % err[:300])
    else:
        name = os.path.basename(mutant)
        where = re.match(r"coulomb: error: (\S*?)(?::(\d+))?: ", lines[0])
        if not where or os.path.basename(where.group(1)) != name:
            problems.append("error does not name %s: %r" % (name, lines[0][:200]))
        elif has_lines and where.group(2) is None:
            problems.append("no line: %r" % lines[0][:200])
    written = set(os.listdir(scratch)) - before
    if written:
        problems.append("wrote %s" % sorted(written))
    if problems:
        failures.append("%s / %s: %s" % (kind, label, "; ".join(problems)))


def campaign(kind, source, command, mutants=xml_mutants, path_errors_have_lines=False):
    """`command(mutant_path, scratch)` gives the argv; the mutant's name is fixed per kind."""
    base = absolute_paths(read(source), os.path.dirname(source))
    with tempfile.TemporaryDirectory() as scratch:
        mutant = os.path.join(scratch, "mutant-" + os.path.basename(source))
        for label, content in mutants(base):
            if label == "attribute deleted" and kind == "scene":
                continue  # every scene attribute has a documented default (configs/README.md)
            write(mutant, content)
            # Mutants whose whole file is wrong (garbage, truncation) may not have a line to name
            # if the reader stops before the first newline; every other mutant must have one.
            check(kind, label, command(mutant, scratch), scratch, mutant, has_lines=label != "binary garbage")
            os.remove(mutant)
        # The path itself: too large, a directory, missing.
        write(mutant, base)
        os.truncate(mutant, (64 << 20) + 1)
        check(kind, "larger than the reader's limit", command(mutant, scratch), scratch, mutant, has_lines=False)
        os.remove(mutant)
        os.mkdir(mutant)
        check(kind, "a directory", command(mutant, scratch), scratch, mutant, has_lines=False)
        os.rmdir(mutant)
        check(kind, "missing", command(mutant, scratch), scratch, mutant, has_lines=False)


T = os.path.join
campaign("team", T(CONFIGS, "teams/baseline.xml"), lambda f, d: [CLI, "tree", "--team", f])
campaign("snapshot", T(CONFIGS, "snapshots/ball-held-shot.xml"),
         lambda f, d: [CLI, "explain", "--team", T(CONFIGS, "teams/baseline.xml"), "--snapshot", f])
campaign("scene", T(CONFIGS, "scenes/msl.xml"), lambda f, d: [CLI, "scene", "--scene", f, "--out", T(d, "out.xml")])
campaign("experiment", T(CONFIGS, "experiments/cmaes-vs-baseline.xml"),
         lambda f, d: [CLI, "train", f, "--results", T(d, "results")])
campaign("mdp", T(CONFIGS, "mdps/corridor.xml"), lambda f, d: [CLI, "mdp", "solve", f])


def tree_command(f, d):
    team = absolute_paths(read(T(CONFIGS, "teams/baseline.xml")), T(CONFIGS, "teams"))
    team = re.sub(r'<tree file="[^"]*"/>', '<tree file="%s"/>' % f, team)
    write(T(d, "team-of-mutant.xml"), team)
    return [CLI, "tree", "--team", T(d, "team-of-mutant.xml")]


# The tree's team is written before each run and so is not "written by" the command.
def tree_campaign():
    base = read(T(CONFIGS, "trees/baseline.xml"))
    with tempfile.TemporaryDirectory() as scratch:
        mutant = T(scratch, "mutant-tree.xml")
        argv = tree_command(mutant, scratch)
        for label, content in xml_mutants(base):
            write(mutant, content)
            check("tree", label, argv, scratch, mutant, has_lines=label != "binary garbage")
            os.remove(mutant)


tree_campaign()

with tempfile.TemporaryDirectory() as logs:
    log = T(logs, "match.jsonl")
    subprocess.run([CLI, "match", "--home", T(CONFIGS, "teams/baseline.xml"), "--away", T(CONFIGS, "teams/chaser.xml"),
                    "--scene", T(CONFIGS, "scenes/msl.xml"), "--minutes", "0.05", "--log", log, "--quiet"], check=True,
                   capture_output=True)
    shutil.copy(log, T(logs, "log-source.jsonl"))
    campaign("replay log", T(logs, "log-source.jsonl"), lambda f, d: [CLI, "stats", f], mutants=log_mutants)

print("%d mutants, %d failed" % (count, len(failures)))
for f in failures:
    print("  " + f)
sys.exit(1 if failures else 0)
