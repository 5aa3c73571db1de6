#!/usr/bin/env python3
"""Checks the render farm templates in scripts/farm/ by running them.

    tests/farm/templates_test.py REFLECT_RENDER SOURCE_DIR

For each template it checks what its scheduler relies on, then does what
the scheduler would: works out every task's inputs, runs the command the
template gives with them (and this build's reflect-render), and checks that
the frames written are the files, byte for byte, of one sequential
reflect-render run of the same frames. The scene is a copy of the project's
walker scene (animated) under a name with a space in it, so that quoting
mistakes show.

  kubernetes-indexed-job.yaml  a batch/v1 Job in Indexed mode; completions
      equal to the chunks of its frame range; a pod failure policy that
      retries exit 4 and does not retry 1 and 2; each index's container
      command run with JOB_COMPLETION_INDEX (the volume's mountPath mapped
      to a temporary folder, the options shrunk to a tiny image).
  openjd-render.yaml  an Open Job Description jobtemplate-2023-09 with the
      TASK_CHUNKING extension; its parameters; a step whose parameter space
      is one CHUNK[INT] over the Frames parameter in chunks of ChunkSize;
      every format string reference defined; each chunk's onRun action run
      with its format strings resolved and its embedded file written out.

Both also check that the task's exit status is reflect-render's (a stand-in
that exits 4), which is what their retry policies act on.

Exit status: 0 passed, 1 failed, 77 skipped (no python3-yaml).
"""

import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

try:
    import yaml
except ImportError:
    print("templates_test: SKIP: python3-yaml is not installed (Debian package python3-yaml)")
    sys.exit(77)

SMALL = ["--width", "160", "--height", "90", "--aa", "none"]


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def run(argv, env=None, expect=0, what=""):
    result = subprocess.run(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if expect is not None and result.returncode != expect:
        raise Failure(f"{what or argv[0]}: exit {result.returncode}, expected {expect}\n{result.stdout[-3000:]}")
    return result


def compare_folders(folder, reference, what):
    names = sorted(os.listdir(folder))
    expected = sorted(os.listdir(reference))
    check(names == expected, f"{what}: wrote {names}, expected {expected}")
    for name in names:
        with open(os.path.join(folder, name), "rb") as a, open(os.path.join(reference, name), "rb") as b:
            check(a.read() == b.read(), f"{what}: {name} differs from the sequential run's")
    return len(names)


def copy_scene(source_dir, folder, gltf_name):
    """The walker scene, its .gltf renamed (its .bin keeps the name the
    .gltf refers to)."""
    os.makedirs(folder, exist_ok=True)
    walker = os.path.join(source_dir, "scenes", "walker")
    shutil.copy(os.path.join(walker, "walker.bin"), folder)
    path = os.path.join(folder, gltf_name)
    shutil.copy(os.path.join(walker, "walker.gltf"), path)
    return path


def stand_in(folder, status):
    """A reflect-render that only exits with `status`."""
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, "reflect-render")
    with open(path, "w") as f:
        f.write(f"#!/bin/sh\nexit {status}\n")
    os.chmod(path, 0o755)
    return path


# ---------------------------------------------------------------- Kubernetes

def failure_action(job, container, exit_code):
    """The action the Job controller takes for a pod whose container exited
    with exit_code: the first podFailurePolicy rule that matches, else
    Count (counted against the backoff limit: retried while it lasts)."""
    for rule in job["spec"].get("podFailurePolicy", {}).get("rules", []):
        codes = rule.get("onExitCodes")
        if not codes:
            continue
        if codes.get("containerName") not in (None, container):
            continue
        inside = exit_code in codes["values"]
        if (codes["operator"] == "In") == inside:
            return rule["action"]
    return "Count"


def test_kubernetes(path, render, source_dir, tmp):
    with open(path) as f:
        job = yaml.safe_load(f)
    check(job.get("apiVersion") == "batch/v1" and job.get("kind") == "Job", "not a batch/v1 Job")
    spec = job["spec"]
    check(spec.get("completionMode") == "Indexed", "completionMode is not Indexed")
    pod = spec["template"]["spec"]
    check(pod.get("restartPolicy") == "Never", "restartPolicy must be Never (for backoffLimitPerIndex and podFailurePolicy)")
    containers = pod["containers"]
    check(len(containers) == 1, "expected one container")
    container = containers[0]
    env = {e["name"]: e.get("value") for e in container.get("env", [])}

    # The chunks: completions must cover the frames, with no index left
    # without any.
    first, last, chunk = int(env["FRAME_FIRST"]), int(env["FRAME_LAST"]), int(env["CHUNK_SIZE"])
    check(first <= last and chunk >= 1, f"bad frame range {first}-{last} or chunk {chunk}")
    chunks = math.ceil((last - first + 1) / chunk)
    completions = spec.get("completions")
    check(completions == chunks,
          f"completions is {completions}; frames {first}-{last} in chunks of {chunk} make {chunks}")
    check(1 <= spec.get("parallelism", 1) <= completions, "parallelism outside 1..completions")
    command = container["command"]
    check(any("JOB_COMPLETION_INDEX" in part for part in command), "the command does not use JOB_COMPLETION_INDEX")

    # Retries by exit status.
    name = container["name"]
    check(spec.get("backoffLimitPerIndex", 0) >= 1, "backoffLimitPerIndex must allow a retry")
    for code in (4, 137):
        check(failure_action(job, name, code) == "Count", f"exit {code} is not retried")
    for code in (1, 2):
        check(failure_action(job, name, code) in ("FailIndex", "FailJob"), f"exit {code} is retried")
    rules = spec["podFailurePolicy"]["rules"]
    check(any(r["action"] == "Ignore" and r.get("onPodConditions") for r in rules),
          "disruptions (evictions, preemption) count as failures")

    # The volume, mapped to a folder here.
    mounts = container.get("volumeMounts", [])
    check(mounts, "no volume for the scene and the frames")
    data = os.path.join(tmp, "k8s volume")

    def on_volume(value):
        for mount in mounts:
            prefix = mount["mountPath"].rstrip("/") + "/"
            if value.startswith(prefix):
                return os.path.join(data, value[len(prefix):])
        raise Failure(f"{value} is not on a mounted volume")

    scene = on_volume(env["SCENE"])
    output = on_volume(env["OUTPUT"])
    copy_scene(source_dir, os.path.dirname(scene), os.path.basename(scene))

    # A tiny range of the same shape: 10 frames in 3 chunks (the last short)
    # and one index past the end, which must render nothing.
    first, last, chunk = 1, 10, 4
    bin_dir = os.path.join(tmp, "k8s bin")
    os.makedirs(bin_dir)
    os.symlink(render, os.path.join(bin_dir, "reflect-render"))
    base_env = dict(os.environ, SCENE=scene, OUTPUT=output, FRAME_FIRST=str(first), FRAME_LAST=str(last),
                    CHUNK_SIZE=str(chunk), PATH=bin_dir + os.pathsep + os.environ.get("PATH", ""))
    indexes = math.ceil((last - first + 1) / chunk)
    # The template's args are the user's reflect-render options; these make
    # the image tiny.
    for index in range(indexes + 1):
        run(command + SMALL, env=dict(base_env, JOB_COMPLETION_INDEX=str(index)), what=f"Kubernetes index {index}")
    reference = os.path.join(tmp, "k8s reference")
    os.makedirs(reference)
    run([render, scene, "-o", os.path.join(reference, os.path.basename(env["OUTPUT"])),
         "--frames", f"{first}-{last}"] + SMALL, what="the sequential run")
    count = compare_folders(os.path.dirname(output), reference, "Kubernetes")

    failing = stand_in(os.path.join(tmp, "k8s failing bin"), 4)
    status = run(command + SMALL, expect=None, env=dict(
        base_env, JOB_COMPLETION_INDEX="0",
        PATH=os.path.dirname(failing) + os.pathsep + os.environ.get("PATH", ""))).returncode
    check(status == 4, f"a reflect-render exiting 4 made the pod exit {status}")
    print(f"templates_test: Kubernetes Indexed Job: {completions} completions cover {env['FRAME_FIRST']}-"
          f"{env['FRAME_LAST']} in chunks of {env['CHUNK_SIZE']}; ran {indexes + 1} indexes: {count} frames "
          f"identical to the sequential run; exit 4 passes through and is retried, 1 and 2 are not")


# ---------------------------------------------------------- Open Job Description

def parse_range(expression):
    """Open Job Description's integer range expression (1-10, 1-10:2, 3,
    lists of these), as its values in order."""
    values = []
    for item in expression.replace(" ", "").split(","):
        match = re.fullmatch(r"(-?\d+)(?:-(-?\d+)(?::(-?\d+))?)?", item)
        check(match, f"not a range expression: {expression!r}")
        start = int(match.group(1))
        end = int(match.group(2)) if match.group(2) else start
        step = int(match.group(3)) if match.group(3) else (1 if end >= start else -1)
        check(step != 0 and (end - start) * step >= 0, f"empty or endless range {item!r}")
        values.extend(range(start, end + (1 if step > 0 else -1), step))
    return values


def format_range(values):
    """Values as a range expression, runs of one step as a-b or a-b:s."""
    parts = []
    i = 0
    while i < len(values):
        j = i
        if i + 1 < len(values):
            step = values[i + 1] - values[i]
            while j + 1 < len(values) and values[j + 1] - values[j] == step:
                j += 1
        if j == i:
            parts.append(str(values[i]))
            i += 1
        elif j == i + 1 and step != 1:
            parts.append(str(values[i]))  # a lone pair: not a stepped run
            i += 1
        else:
            parts.append(f"{values[i]}-{values[j]}" + ("" if step == 1 else f":{step}"))
            i = j + 1
    return ",".join(parts)


def make_chunks(values, size, constraint):
    """The chunks a scheduler makes with defaultTaskCount `size`."""
    if constraint == "NONCONTIGUOUS":
        return [format_range(values[i:i + size]) for i in range(0, len(values), size)]
    chunks, current = [], []
    for value in values:
        if current and (len(current) == size or value != current[-1] + 1):
            chunks.append(f"{current[0]}-{current[-1]}")
            current = []
        current.append(value)
    if current:
        chunks.append(f"{current[0]}-{current[-1]}")
    return chunks


FORMAT = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_.]*)\s*\}\}")


def references(node):
    if isinstance(node, str):
        return set(FORMAT.findall(node))
    if isinstance(node, dict):
        return set().union(*(references(v) for v in node.values())) if node else set()
    if isinstance(node, list):
        return set().union(*(references(v) for v in node)) if node else set()
    return set()


def resolve(text, values):
    def value(match):
        name = match.group(1)
        if name not in values:
            raise Failure(f"format string {{{{{name}}}}} has no value")
        return values[name]
    return FORMAT.sub(value, text)


def job_parameters(template, given):
    """Every job parameter's value: given, else its default, checked against
    its constraints as a submission would be."""
    values = {}
    for definition in template["parameterDefinitions"]:
        name, kind = definition["name"], definition["type"]
        check(name in given or "default" in definition, f"parameter {name} has no value")
        value = given.get(name, definition.get("default"))
        if kind == "INT":
            value = int(value)
            check(definition.get("minValue", value) <= value <= definition.get("maxValue", value),
                  f"{name}={value} is out of range")
        if "allowedValues" in definition:
            check(value in definition["allowedValues"], f"{name}={value} is not allowed")
        if kind == "STRING":
            check(len(str(value)) >= definition.get("minLength", 0), f"{name} is too short")
        if kind == "PATH":
            value = os.path.abspath(value)
        values[name] = str(value)
    return values


def test_openjd(path, render, source_dir, tmp):
    with open(path) as f:
        template = yaml.safe_load(f)
    check(template.get("specificationVersion") == "jobtemplate-2023-09", "specificationVersion is not jobtemplate-2023-09")
    check("TASK_CHUNKING" in template.get("extensions", []), "CHUNK[INT] needs the TASK_CHUNKING extension")
    definitions = {d["name"]: d for d in template["parameterDefinitions"]}
    check(len(definitions) == len(template["parameterDefinitions"]), "a parameter is defined twice")
    expected = {"SceneFile": "PATH", "Frames": "STRING", "ChunkSize": "INT", "OutputDir": "PATH",
                "OutputPattern": "STRING", "RenderCommand": "STRING"}
    for name, kind in expected.items():
        check(name in definitions and definitions[name]["type"] == kind, f"parameter {name} ({kind}) is missing")
    check(definitions["SceneFile"].get("objectType") == "FILE" and definitions["SceneFile"].get("dataFlow") == "IN",
          "SceneFile is not an input file")
    check(definitions["OutputDir"].get("objectType") == "DIRECTORY"
          and definitions["OutputDir"].get("dataFlow") in ("OUT", "INOUT"), "OutputDir is not an output folder")

    steps = template["steps"]
    check(len(steps) == 1, "expected one step")
    step = steps[0]
    task_parameters = step["parameterSpace"]["taskParameterDefinitions"]
    chunked = [p for p in task_parameters if p["type"] == "CHUNK[INT]"]
    check(len(task_parameters) == 1 and len(chunked) == 1, "the parameter space is not one CHUNK[INT]")
    frame = chunked[0]
    check(frame["range"].replace(" ", "") == "{{Param.Frames}}", "the chunked range is not {{Param.Frames}}")
    check(str(frame["chunks"]["defaultTaskCount"]).replace(" ", "") == "{{Param.ChunkSize}}",
          "the chunk size is not {{Param.ChunkSize}}")
    constraint = frame["chunks"]["rangeConstraint"]
    check(constraint in ("CONTIGUOUS", "NONCONTIGUOUS"), f"rangeConstraint {constraint}")

    script = step["script"]
    files = {f["name"]: f for f in script.get("embeddedFiles", [])}
    known = ({f"Param.{n}" for n in definitions} | {f"RawParam.{n}" for n in definitions}
             | {f"Task.Param.{frame['name']}", f"Task.RawParam.{frame['name']}"}
             | {f"Task.File.{n}" for n in files} | {"Session.WorkingDirectory"})
    unknown = references(template) - known
    check(not unknown, f"format strings refer to undefined names: {sorted(unknown)}")
    on_run = script["actions"]["onRun"]

    # A submission: a scene whose path has spaces, an output folder that
    # does not exist yet, a frame list with a gap and a step, this build's
    # reflect-render, a tiny image.
    scene = copy_scene(source_dir, os.path.join(tmp, "openjd scenes"), "shot 01.gltf")
    output_dir = os.path.join(tmp, "openjd out", "frames")
    frames = "1-5,8-16:2"
    given = {"SceneFile": scene, "OutputDir": output_dir, "Frames": frames, "ChunkSize": 4,
             "Width": 160, "Height": 90, "AntiAliasing": "none", "RenderCommand": render}
    values = job_parameters(template, given)
    chunk_size = int(resolve(str(frame["chunks"]["defaultTaskCount"]), {f"Param.{k}": v for k, v in values.items()}))
    chunks = make_chunks(parse_range(resolve(frame["range"], {f"Param.{k}": v for k, v in values.items()})),
                         chunk_size, constraint)
    check(len(chunks) == 3, f"chunks {chunks}")

    def run_chunk(chunk, parameters, expect):
        session = tempfile.mkdtemp(prefix="session-", dir=tmp)
        names = {}
        for key, value in parameters.items():
            names[f"Param.{key}"] = names[f"RawParam.{key}"] = value
        names[f"Task.Param.{frame['name']}"] = names[f"Task.RawParam.{frame['name']}"] = chunk
        names["Session.WorkingDirectory"] = session
        for name, embedded in files.items():
            file_path = os.path.join(session, embedded.get("filename", name))
            names[f"Task.File.{name}"] = file_path
        for name, embedded in files.items():
            with open(names[f"Task.File.{name}"], "w") as f:
                f.write(resolve(embedded["data"], names))
            if embedded.get("runnable"):
                os.chmod(names[f"Task.File.{name}"], 0o755)
        argv = [resolve(on_run["command"], names)] + [resolve(a, names) for a in on_run.get("args", [])]
        return run(argv, expect=expect, what=f"the OpenJD task for chunk {chunk}").returncode

    for chunk in chunks:
        run_chunk(chunk, values, 0)
    reference = os.path.join(tmp, "openjd reference")
    os.makedirs(reference)
    run([render, scene, "-o", os.path.join(reference, values["OutputPattern"]), "--frames", frames] + SMALL,
        what="the sequential run")
    count = compare_folders(output_dir, reference, "OpenJD")

    failing = stand_in(os.path.join(tmp, "openjd failing bin"), 4)
    status = run_chunk(chunks[0], dict(values, RenderCommand=failing), None)
    check(status == 4, f"a reflect-render exiting 4 made the task exit {status}")
    print(f"templates_test: OpenJD job template: Frames {frames} in chunks of {chunk_size} ({constraint}): "
          f"{', '.join(chunks)}; {count} frames identical to the sequential run; the exit status passes through")


def main():
    if len(sys.argv) != 3:
        print("usage: templates_test.py REFLECT_RENDER SOURCE_DIR", file=sys.stderr)
        return 2
    render, source_dir = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    os.environ.setdefault("VK_DRIVER_FILES", "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
    farm = os.path.join(source_dir, "scripts", "farm")
    tmp = tempfile.mkdtemp(prefix="farm-templates.")
    try:
        test_kubernetes(os.path.join(farm, "kubernetes-indexed-job.yaml"), render, source_dir, tmp)
        test_openjd(os.path.join(farm, "openjd-render.yaml"), render, source_dir, tmp)
    except Failure as failure:
        print(f"templates_test: FAIL: {failure}")
        return 1
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print("templates_test: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
