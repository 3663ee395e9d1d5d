#!/usr/bin/python3
"""The mutation harness: each break of the lighting contract, made on purpose, must fail a test.

Usage: tools/mutation_test.py [BUILD_DIR] [--only NAME...]      (BUILD_DIR: build, the default preset's)

Each mutation below replaces one piece of text in one file and runs the GPU tests (shadelab_gpu_tests,
every test, four gtest shards two at a time) against it:
  - a shader mutation is made in a copy of shaders/, checked to compile with glslangValidator, and
    loaded at run time through SHADELAB_SHADER_DIR (src/gpu/shaders.h): no rebuild;
  - a C++ mutation is made in a copy of its one source file, compiled with that file's own command
    from the build (ninja -t commands) into an object of its own, and linked ahead of
    libshadelab_core.a into copies of shadelab_gpu_tests and shadelab_unit_tests, which run too. The
    build itself is never touched.
First the unmutated shaders are run the same way, which must pass: a test that fails there would be
counted as a kill. The harness prints a table of each mutation and the tests that failed, and exits 0
only when every mutation made at least one test fail (1 if one survived, 2 if a mutation no longer
applies to the code or does not compile). tools/test-all.sh runs it.
"""
import concurrent.futures
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


class Mutation:
    def __init__(self, name, path, old, new):
        self.name, self.path, self.old, self.new = name, path, old, new
        self.cpu = not path.startswith("shaders/")


# The contract's breaks (README, "The lighting contract"). Each `old` must occur exactly once.
MUTATIONS = [
    Mutation("specular where N.L <= 0", "shaders/lighting.glsl",
             """        if (NdotL > 0.0) {
            if ((TERMS & SHADELAB_TERM_DIFFUSE) != 0)
                I += ld * md * NdotL;
            if (specular)
                I += ls * ms * specular_power(base, n);
        }""",
             """        if (NdotL > 0.0) {
            if ((TERMS & SHADELAB_TERM_DIFFUSE) != 0)
                I += ld * md * NdotL;
        }
        if (specular)
            I += ls * ms * specular_power(base, n);"""),
    Mutation("R = 2(N.L)N - L with 1 for its 2", "shaders/lighting.glsl",
             "base = (2.0 * Nl * Ne - dot(l, e) * NN)", "base = (1.0 * Nl * Ne - dot(l, e) * NN)"),
    Mutation("Gouraud clamped at each vertex", "shaders/gouraud.vert",
             "out_color = illuminate(P.xyz, mat3(object.normal_matrix) * in_normal, object_material());",
             "out_color = clamp(illuminate(P.xyz, mat3(object.normal_matrix) * in_normal, object_material()), 0.0, 1.0);"),
    Mutation("|N| dropped from the cosines", "shaders/lighting.glsl",
             "float NN = dot(N, N);", "float NN = 1.0;"),
    Mutation("normal matrix mat3(M), not the inverse transpose", "src/scene/transforms.cpp",
             "return glm::transpose(glm::inverse(glm::dmat3(model)));", "return glm::dmat3(model);"),
    Mutation("clockwise face normals (flat)", "src/gpu/scene_gpu.cpp",
             "push(mesh.positions[idx[k]], face_normal(p0, p1, p2),", "push(mesh.positions[idx[k]], face_normal(p0, p2, p1),"),
    Mutation("flat lit at a vertex, not the centroid", "shaders/flat.vert",
             "vec3 C = (object.model * vec4(in_centroid, 1.0)).xyz;", "vec3 C = (object.model * vec4(in_position, 1.0)).xyz;"),
    Mutation("directional light's sign flipped", "shaders/lighting.glsl",
             "return light.position.xyz - P * light.position.w;",
             "return light.position.w > 0.5 ? light.position.xyz - P : -light.position.xyz;"),
    Mutation("ambient times N.L", "shaders/lighting.glsl",
             "I += la * ma;", "I += la * ma * NdotL;"),
    Mutation("n replaced by n/2", "shaders/lighting.glsl",
             "float n = material.specular.w;", "float n = material.specular.w * 0.5;"),
    Mutation("Blinn's |h| dropped, H not of unit length", "shaders/lighting.glsl",
             "base = dot(N, h) / divisor(sqrt(NN * dot(h, h)));", "base = dot(N, h) / divisor(sqrt(NN));"),
]

# The modules the GPU tests draw with (CMakeLists.txt's shadelab_add_shaders), checked to compile.
MODULES = ["flat.vert", "flat.frag", "gouraud.vert", "gouraud.frag", "phong.vert", "phong.frag", "reference.vert", "reference.frag"]
SHARDS = 4


def mutate(text, m):
    if text.count(m.old) != 1:
        raise SystemExit(f"mutation_test.py: '{m.name}': its text is in {m.path} {text.count(m.old)} times, not once: "
                         "update the mutation to the code")
    return text.replace(m.old, m.new)


def failures(log):
    """The tests gtest lists as failed, or the way the process ended when it listed none."""
    names = []
    for line in log.splitlines():
        match = re.match(r"\[  FAILED  \] ([A-Za-z_][^ ,]*)", line)
        if match and match.group(1) not in names:
            names.append(match.group(1))
    return names


def run_gtest(binary, env, out_dir, shards):
    """Runs every test of `binary` in `shards` gtest shards, two processes at a time; returns
    (failed test names, what ended a process that failed without naming a test)."""
    def shard(i):
        e = dict(env, GTEST_TOTAL_SHARDS=str(shards), GTEST_SHARD_INDEX=str(i))
        p = subprocess.run([binary], env=e, cwd=out_dir, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           errors="replace")
        return p.returncode, p.stdout
    names, broken = [], []
    with concurrent.futures.ThreadPoolExecutor(2) as pool:
        for code, log in pool.map(shard, range(shards)):
            found = failures(log)
            names += [n for n in found if n not in names]
            if code != 0 and not found:
                broken.append(f"{os.path.basename(binary)} exited {code}: " + (log.strip().splitlines() or [""])[-1][:120])
    return names, broken


def ninja_commands(build, target):
    return subprocess.run(["ninja", "-C", build, "-t", "commands", target], check=True, stdout=subprocess.PIPE,
                          text=True).stdout.splitlines()


def build_mutant(build, m, text, work):
    """Copies of the GPU and unit test binaries with `m`'s source file replaced by `text`."""
    source = os.path.join(ROOT, m.path)
    copy = os.path.join(work, os.path.basename(m.path))
    with open(copy, "w") as f:
        f.write(text)
    obj = os.path.join(work, "mutant.o")
    binaries = []
    for target in ("tests/shadelab_gpu_tests", "tests/shadelab_unit_tests"):
        commands = ninja_commands(build, target)
        if not os.path.exists(obj):
            compile_line = next(c for c in commands if f" -c {source}" in c)
            # The file's own flags; its object, its depfile and its folder for quoted includes are the copy's.
            compile_line = re.sub(r" -MD| -MT \S+| -MF \S+", "", compile_line)
            compile_line = re.sub(r" -o \S+", " -o " + shlex.quote(obj), compile_line)
            compile_line = compile_line.replace(f" -c {source}", f" -iquote {shlex.quote(os.path.dirname(source))} -c {shlex.quote(copy)}")
            subprocess.run(compile_line, shell=True, cwd=build, check=True)
        # The link alone, of the commands ninja chains there (gtest_discover_tests' would list the build's tests).
        out = os.path.join(work, os.path.basename(target))
        link = next((part for part in commands[-1].split(" && ") if f"-o {target} " in part), "")
        if " libshadelab_core.a " not in link:
            raise SystemExit(f"mutation_test.py: cannot read the link command of {target}")
        link = link.replace(f"-o {target} ", f"-o {shlex.quote(out)} ").replace(" libshadelab_core.a ", f" {shlex.quote(obj)} libshadelab_core.a ", 1)
        subprocess.run(link, shell=True, cwd=build, check=True)
        binaries.append(out)
    return binaries


def check_compiles(shader_dir):
    for module in MODULES:
        for define in ([], ["-DWRITE_ID"]) if module.endswith(".frag") else ([],):
            p = subprocess.run(["glslangValidator", "-V", "--target-env", "vulkan1.2", "-I" + shader_dir, *define, "-o", os.devnull,
                                os.path.join(shader_dir, module)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            if p.returncode != 0:
                return f"{module}{' WRITE_ID' if define else ''}: " + p.stdout.strip().splitlines()[-1]
    return None


def main():
    args = sys.argv[1:]
    only = []
    if "--only" in args:
        only = args[args.index("--only") + 1:]
        args = args[:args.index("--only")]
    build = os.path.abspath(args[0] if args else os.path.join(ROOT, "build"))
    gpu_tests = os.path.join(build, "tests", "shadelab_gpu_tests")
    if not os.path.exists(gpu_tests):
        raise SystemExit(f"mutation_test.py: {gpu_tests} is not built (cmake --build --preset default)")
    start = time.monotonic()
    work = tempfile.mkdtemp(prefix="shadelab-mutants-")
    try:
        # A copy, so that a rebuild while the harness runs does not change the binary under it.
        shutil.copy2(gpu_tests, os.path.join(work, "shadelab_gpu_tests"))
        gpu_tests = os.path.join(work, "shadelab_gpu_tests")
        runtime = os.path.join(work, "xdg-runtime")
        os.mkdir(runtime, 0o700)
        env = dict(os.environ, SHADELAB_VALIDATION="1", LP_NUM_THREADS="2", XDG_RUNTIME_DIR=runtime,
                   SHADELAB_TEST_OUT=os.path.join(work, "out"))
        env.pop("SHADELAB_SHADER_DIR", None)

        # The unmutated shaders through the same run-time path must pass, or a failure would read as a kill.
        base = os.path.join(work, "shaders")
        shutil.copytree(os.path.join(ROOT, "shaders"), base)
        t0 = time.monotonic()
        names, broken = run_gtest(gpu_tests, dict(env, SHADELAB_SHADER_DIR=base), work, SHARDS)
        if names or broken:
            raise SystemExit("mutation_test.py: the unmutated shaders fail through SHADELAB_SHADER_DIR: " + ", ".join(names + broken))
        print(f"unmutated shaders through SHADELAB_SHADER_DIR: every GPU test passes ({time.monotonic() - t0:.0f} s)", flush=True)

        rows, survivors, errors = [], [], []
        for m in MUTATIONS:
            if only and m.name not in only:
                continue
            t0 = time.monotonic()
            with open(os.path.join(ROOT, m.path)) as f:
                text = mutate(f.read(), m)
            here = os.path.join(work, "m")
            shutil.rmtree(here, ignore_errors=True)
            os.mkdir(here)
            if m.cpu:
                try:
                    gpu, unit = build_mutant(build, m, text, here)
                except subprocess.CalledProcessError as e:
                    errors.append(f"{m.name}: does not build ({e})")
                    continue
                names, broken = run_gtest(gpu, env, here, SHARDS)
                unit_names, unit_broken = run_gtest(unit, env, here, 1)
                names, broken = names + unit_names, broken + unit_broken
            else:
                shaders = os.path.join(here, "shaders")
                shutil.copytree(os.path.join(ROOT, "shaders"), shaders)
                with open(os.path.join(shaders, os.path.basename(m.path)), "w") as f:
                    f.write(text)
                error = check_compiles(shaders)
                if error:
                    errors.append(f"{m.name}: does not compile: {error}")
                    continue
                names, broken = run_gtest(gpu_tests, dict(env, SHADELAB_SHADER_DIR=shaders), here, SHARDS)
            failed = names + broken
            if not failed:
                survivors.append(m.name)
            rows.append((m, failed, time.monotonic() - t0))
            print(f"  {m.name}: {len(failed)} failed ({time.monotonic() - t0:.0f} s)", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)

    print("\n| mutation | where | tests that failed |\n|---|---|---|")
    for m, failed, _ in rows:
        shown = ", ".join(failed[:6]) + (f", and {len(failed) - 6} more" if len(failed) > 6 else "")
        print(f"| {m.name} | `{m.path}` | {len(failed)}: {shown or 'none: SURVIVED'} |")
    killed = sum(1 for _, failed, _ in rows if failed)
    print(f"\nmutation score: {killed} of {len(rows)} mutations killed; {time.monotonic() - start:.0f} s in all")
    for e in errors:
        print(f"error: {e}")
    if errors:
        return 2
    if survivors:
        print("survived (no test failed): " + "; ".join(survivors))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
