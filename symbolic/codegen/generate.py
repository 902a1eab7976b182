"""``tmdyn generate``: write generated/<variant>/ from the symbolic model.

Deterministic: the same sources and CasADi version give the same bytes. A
variant whose manifest already records the current source digest, CasADi
version and structure, and whose files match their recorded hashes, is not
regenerated. Each variant is written to a temporary directory and moved into
place, so a failed generation leaves the previous one intact.
"""
from __future__ import annotations

import ast
import gzip
import os
import shutil
import sys
import tempfile
from pathlib import Path

import casadi as ca

from tmdyn import generated

from . import hoisting, integrators, lane_tangent, tangent_linear
from .variants import VARIANTS, build

# Called a few times per run (energy checks), not per step: kept out of the C, run from the bundle.
VM_ONLY = ("mechanical_energy", "steady_velocity", "excitation_positions")
# Not stored at all: the runtime derives it by AD from the serialized acceleration (stored, its
# derivative kernels were most of the C and megabytes of the bundle for the flexible motor).
DERIVED = {"acceleration_jacobian": "acceleration"}



def _function_entry(f: ca.Function, doc: str, units_in=None, units_out=None) -> dict:
    units_in = units_in or {}
    units_out = units_out or {}
    return {
        "doc": doc,
        "inputs": [{"name": f.name_in(i), "shape": list(f.size_in(i)), "unit": units_in.get(f.name_in(i), "")}
                   for i in range(f.n_in())],
        "outputs": [{"name": f.name_out(i), "shape": list(f.size_out(i)), "unit": units_out.get(f.name_out(i), "")}
                    for i in range(f.n_out())],
    }


SYSTEM_DOCS = {
    "acceleration": "q_ddot = M^-1 Q(q, q_dot, time, parameters): the equations of motion",
    "outputs": "y(q, q_dot, time, parameters): stacked outputs, layout in manifest 'outputs'",
    "mechanical_energy": "Kinetic energy 1/2 q_dot' M q_dot and potential energy (gravity, mounts, contacts)",
    "acceleration_jacobian": "d q_ddot / d q and d q_ddot / d q_dot (linearization, stability bound)",
    "steady_velocity": "q_dot of steady running: group_rates[g] times a factor on the coordinates of group g "
                       "(a wheelset's rotation and its rotor's spin under creep), 0 elsewhere",
    "excitation_positions": "Distances along the excitation table at which the model reads it (time, parameters)",
    "acceleration_warm": "(q_ddot, solver_memory_next) = acceleration with every iterative solve started at the "
                         "solver memory (the last step's roots); layout in manifest 'solver_memory'",
    "outputs_warm": "y with every iterative solve started at the solver memory",
    "solver_memory": "The solver memory of the cold solves at (q, q_dot, time): where a run's warm chain starts",
    "step_zhai": "One step of Zhai's explicit two-step method on carry [q; q_dot; a_prev; step_count; solver_memory]",
    "step_rk4": "One classical Runge-Kutta step on carry [q; q_dot; a_prev; step_count; solver_memory]",
    "sample_zhai": "The first Zhai step of an output sample and the sample's row [time; q; q_dot; y] of the carry's "
                   "state (the compiled fixed-step loop calls it once per sample and step_zhai between)",
    "sample_rk4": "The first RK4 step of an output sample and the sample's row [time; q; q_dot; y] of the carry's "
                  "state (the compiled fixed-step loop calls it once per sample and step_rk4 between)",
}


PACKAGE = "tmdyn.symbolic"


def _module_file(module: str) -> str | None:
    """The file, relative to ``symbolic/``, of a module of ``tmdyn.symbolic`` given by its dotted name
    below the package ("codegen.generate", "" for the package itself); None if there is none."""
    root = generated.SYMBOLIC_DIR
    base = module.replace(".", "/")
    for rel in ((f"{base}.py", f"{base}/__init__.py") if base else ("__init__.py",)):
        if (root / rel).is_file():
            return rel
    return None


def _local_imports(rel: str) -> set[str]:
    """Files (relative to ``symbolic/``) of the symbolic modules that the file ``rel`` imports, relative or
    absolute, with the packages on the way (their ``__init__.py`` runs too)."""
    tree = ast.parse((generated.SYMBOLIC_DIR / rel).read_text())
    package = rel.removesuffix(".py").removesuffix("/__init__").split("/")
    if not rel.endswith("__init__.py"):
        package = package[:-1]
    elif package == ["__init__"]:
        package = []
    modules = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package[:len(package) - node.level + 1] + ([node.module] if node.module else [])
                base = ".".join(p for p in parts if p)
            elif (node.module or "") == PACKAGE or (node.module or "").startswith(PACKAGE + "."):
                base = node.module.removeprefix(PACKAGE).lstrip(".")
            else:
                continue
            modules.add(base)
            modules.update(f"{base}.{alias.name}".lstrip(".") for alias in node.names)
        elif isinstance(node, ast.Import):
            modules.update(alias.name.removeprefix(PACKAGE + ".") for alias in node.names
                           if alias.name.startswith(PACKAGE + "."))
    found = set()
    for module in modules:
        parts = module.split(".") if module else []
        for i in range(len(parts) + 1):  # the module and every package above it
            rel_file = _module_file(".".join(parts[:i]))
            if rel_file:
                found.add(rel_file)
    return found


def source_closure(variant: str) -> list[str]:
    """The symbolic source files a variant is built from: its builder and the generator, and their imports.

    Found by reading the import statements, so the answer does not depend on
    what the current process happens to have imported.
    """
    builder = _module_file(VARIANTS[variant]["builder"].split(":")[0].removeprefix(PACKAGE).lstrip("."))
    todo, seen = ["__init__.py", "codegen/__init__.py", "codegen/generate.py", builder], set()
    while todo:
        rel = todo.pop()
        if rel in seen:
            continue
        seen.add(rel)
        todo.extend(_local_imports(rel) - seen)
    return sorted(seen)


def build_variant(variant: str) -> tuple[dict, list[ca.Function], dict[str, str]]:
    """All CasADi functions of a variant, in a fixed order, its manifest (without file hashes), and C
    written by tmdyn itself per library (the sensitivity library in lanes), after CasADi's."""
    spec = VARIANTS[variant]
    system = build(variant)
    from ..system import build_functions
    cs = build_functions(system)
    sources = source_closure(variant)
    n = system.n
    units_system = {"q": "see states", "q_dot": "see states (per second)", "time": "s",
                    "parameters": "see parameters", "q_ddot": "see states (per second squared)",
                    "kinetic_energy": "J", "potential_energy": "J", "y": "see outputs"}
    functions, entries = [], {}
    laws = {i.law.name: i.law for i in system.interactions}
    laws.update({law.name: law for law in system.extra_laws})
    for name in sorted(laws):  # the kernels the system calls, and laws exported for users alone
        law = laws[name]
        f = cs.kernels[name] if name in cs.kernels else law.to_casadi()
        functions.append(f)
        entries[name] = {**_function_entry(f, law.doc, {p.name: p.unit for p in law.inputs},
                                           {p.name: p.unit for p in law.outputs}), "kind": "law"}
    codegen = spec.get("codegen", {})
    if codegen.get("expand_system"):
        cs.functions = {name: f.expand() for name, f in cs.functions.items()}
    for name in ("acceleration", "outputs", "mechanical_energy", "acceleration_jacobian", "steady_velocity",
                 "excitation_positions", "acceleration_warm", "outputs_warm", "solver_memory"):
        if name not in cs.functions:
            continue
        f = cs.functions[name]
        entries[name] = {**_function_entry(f, SYSTEM_DOCS[name], units_system, units_system), "kind": "system"}
        if name in DERIVED:
            entries[name].update({"compiled": False, "derived_from": DERIVED[name]})
            continue
        functions.append(f)
        if name in VM_ONLY:
            entries[name]["compiled"] = False
    # the time loop carries the solver memory, if there is one, and calls the warm functions
    warm = "acceleration_warm" in cs.functions
    acc = cs.functions["acceleration_warm" if warm else "acceleration"]
    sampler = cs.functions["acceleration_outputs_warm" if warm else "acceleration_outputs"]
    n_p_vector = acc.size1_in(3)  # the parameters, the excitation table if the system has one, the time step
    steps = {"zhai": integrators.zhai_step(acc, n, n_p_vector), "rk4": integrators.rk4_step(acc, n, n_p_vector)}
    firsts = {method: integrators.sample_step(steps[method], sampler, acc, n) for method in integrators.METHODS}
    zhai_calls = steps["zhai"]  # the step as a call of the acceleration, for the lane tangents' dual
    if codegen.get("expand_system"):
        # Zhai's step as one SX graph: its update fused with the acceleration's code, no copies between
        # them (-3.5 % per step on the rig, the same bits); RK4's four stages stay calls (4x the C)
        steps["zhai"], firsts["zhai"] = steps["zhai"].expand(), firsts["zhai"].expand()
    carry_text = "[q; q_dot; a; step_count" + ("; solver_memory]" if warm else "]")
    units_int = {"carry": carry_text, "carry_next": carry_text, "dt": "s",
                 "parameters": "see parameters", "carry_end": carry_text,
                 "samples": "rows [time; q; q_dot; y], one column per sample",
                 "row": "[time; q; q_dot; y] (manifest sample_rows)"}
    for method in integrators.METHODS:
        for f, kind in ((steps[method], "step"), (firsts[method], "sample")):
            functions.append(f)
            entries[f.name()] = {**_function_entry(f, SYSTEM_DOCS[f.name()], units_int, units_int), "kind": kind}
    hoisted = None  # the manifest's entry: none without a hoisted loop
    if codegen.get("expand_system"):
        loop = _hoisted_loop_functions(acc, sampler, cs.functions["outputs"], n)
        units_hoisted = {**units_system, **units_int, "hoisted_parameters": "see parameters, then manifest hoisting"}
        for f in loop["functions"]:
            functions.append(f)
            entries[f.name()] = {**_function_entry(f, _hoisted_doc(f.name()), units_hoisted, units_hoisted),
                                 "kind": "hoisted"}
        hoisted = {"size": loop["size"], "derived": loop["size"] - n_p_vector,
                   "functions": [f.name() for f in loop["functions"]]}
    for method in integrators.METHODS:
        for d in integrators.DECIMATIONS:
            f = integrators.chunk(steps[method], firsts[method], n, d)
            functions.append(f)
            entries[f.name()] = {**_function_entry(
                f, f"{integrators.SAMPLES_PER_CHUNK} samples of {d} {method} steps each, each sample taken at the "
                   f"start of its steps (rows: the carry's state, then every {d} steps)", units_int, units_int),
                "kind": "chunk", "method": method, "decimation": d}

    expand = bool(codegen.get("expand_system"))
    outputs_function = cs.functions["outputs_warm" if warm else "outputs"]
    tangent_functions = tangent_linear.functions(acc, outputs_function, n, len(system.parameters), expand)
    lanes = bool(codegen.get("lane_tangents"))
    for f in tangent_functions:
        functions.append(f)
        entries[f.name()] = {**_function_entry(f, _sensitivity_doc(f.name()), units_int, units_int),
                             "kind": "sensitivity", "library": "sensitivity"}
        if f.name().startswith("tangent_chunk_zhai_"):
            entries[f.name()]["decimation"] = int(f.name().rsplit("_", 1)[1])
        if lanes:  # compiled from the lane C below; the serialized CasADi function is the VM's
            entries[f.name()]["code"] = "lanes"
    extra_c = {}
    if lanes:
        extra_c["sensitivity"] = lane_tangent.sensitivity_library_c(
            acc, outputs_function, zhai_calls, {f.name(): f for f in tangent_functions}, n,
            len(system.parameters), tangent_linear.DIRECTIONS, integrators.SAMPLES_PER_CHUNK)

    outputs = [{"name": o.name, "unit": o.unit, "description": o.description, "offset": off,
                "size": o.size, "dims": list(o.dims),
                **({"limit": o.limit, "limit_reason": o.limit_reason, "limit_kind": o.limit_kind}
                   if o.limit is not None else {})}
               for o, off in cs.output_layout]
    manifest = {
        "format": generated.MANIFEST_FORMAT,
        "variant": variant,
        "description": spec["description"],
        "structure": dict(spec["structure"]),
        "codegen": dict(spec.get("codegen", {})),
        "symbolic_sources": sources,
        "symbolic_source_digest": generated.symbolic_source_digest(sources),
        "casadi_version": ca.__version__,
        "states": [{"name": c.name, "unit": c.unit, "description": c.description,
                    **({"cyclic": True} if c.cyclic else {})}
                   for c in system.coordinates],
        "rates": [{"name": c.rate_name, "unit": c.rate_unit, "description": f"rate of {c.name}"}
                  for c in system.coordinates],
        "parameters": [p.manifest_entry() for p in system.parameters],
        "relations": [r.manifest_entry() for r in system.relations],
        "excitation": None if system.excitation is None else system.excitation.manifest_entry(),
        **({"lookup_tables": [t.manifest_entry() for t in system.lookup_tables]} if system.lookup_tables else {}),
        "parameter_vector": {
            "layout": ["parameters", "excitation_table", *(["lookup_tables"] if system.lookup_tables else []),
                       "time_step"],
            "size": len(system.parameters) + system.tables_size + 1,
            "time_step": {"unit": "s", "description": "Step of the fixed-step integrator the equations are evaluated "
                          "for: coefficients that jump in time (the mesh stiffness) are averaged over the step's "
                          "weight (Zhai: the hat over t +- dt, at t = 0 the ramp over [0, dt]); 0: the equations "
                          "themselves, point values. simulate sets dt for Zhai's method, 0 for RK4"}},
        "steady_state_groups": [sorted(g) for g in system.steady_rates],
        "inputs": [{"name": "time", "unit": "s", "description": "Time"}],
        "outputs": outputs,
        "output_size": sum(o["size"] for o in outputs),
        "carry": {"layout": ["q", "q_dot", "a", "step_count"] + (["solver_memory"] if warm else []),
                  "size": integrators.carry_size(n, cs.memory_size)},
        "solver_memory": {"size": cs.memory_size,
                          "layout": [{"interaction": inter, "name": port.name, "unit": port.unit, "offset": offset,
                                      "size": port.size, "description": port.description}
                                     for inter, port, offset in cs.memory_layout]},
        "sample_rows": {"layout": ["time", "q", "q_dot", "y"], "size": 1 + 2 * n + sum(o["size"] for o in outputs)},
        "integrators": {"methods": list(integrators.METHODS), "decimations": list(integrators.DECIMATIONS),
                        "samples_per_chunk": integrators.SAMPLES_PER_CHUNK,
                        "zhai": {"psi": integrators.ZHAI_PSI, "phi": integrators.ZHAI_PHI}},
        "hoisting": hoisted,
        "sensitivity": {"directions": tangent_linear.DIRECTIONS, "decimations": list(tangent_linear.DECIMATIONS),
                        "tangent_layout": ["dq", "dq_dot", "da_prev"], "c_file": f"{variant}_sensitivity.c",
                        "sample_tangent_rows": ["dq", "dq_dot", "dy"],
                        "code": "lanes" if lanes else "casadi"},
        "functions": entries,
        "aliases": dict(spec.get("aliases", {})),
    }
    return manifest, functions, extra_c


def _hoisted_loop_functions(acc: ca.Function, sampler: ca.Function, outputs: ca.Function, n: int) -> dict:
    """What the compiled loops call instead of acceleration, outputs, step_<method> and sample_<method>: their
    twins on the hoisted parameter vector (:mod:`tmdyn.symbolic.codegen.hoisting`), and ``hoisted_parameters``
    that makes it."""
    hoisted_parameters, twins = hoisting.hoist({"acceleration": acc, "outputs": outputs,
                                                "acceleration_outputs": sampler})
    size = hoisted_parameters.size1_out(0)
    acc_h, sampler_h = twins["acceleration"], twins["acceleration_outputs"]
    steps = {"zhai": integrators.zhai_step(acc_h, n, size), "rk4": integrators.rk4_step(acc_h, n, size)}
    loop = [hoisted_parameters, acc_h, twins["outputs"]]
    for method, step in steps.items():
        first = integrators.sample_step(step, sampler_h, acc_h, n)
        if method == "zhai":  # as the plain Zhai step: one SX graph
            loop += [step.expand(f"step_{method}_hoisted"), first.expand(f"sample_{method}_hoisted")]
        else:
            loop += [_renamed(step, f"step_{method}_hoisted"), _renamed(first, f"sample_{method}_hoisted")]
    return {"functions": loop, "size": size}


def _renamed(f: ca.Function, name: str) -> ca.Function:
    """``f`` under another name: a function that calls it."""
    args = [ca.MX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(f.n_in())]
    return ca.Function(name, args, f.call(args), [f.name_in(i) for i in range(f.n_in())],
                       [f.name_out(i) for i in range(f.n_out())])


def _hoisted_doc(name: str) -> str:
    if name == "hoisted_parameters":
        return ("[parameters; derived]: the parameter vector, then every quantity of the parameters alone that "
                "the functions *_hoisted read instead of computing it (symbolic/codegen/hoisting.py)")
    return f"{name.removesuffix('_hoisted')} on the hoisted parameter vector (hoisted_parameters): the same bits"


def _sensitivity_doc(name: str) -> str:
    if name in ("acceleration_tangent", "outputs_tangent"):
        what = "q_ddot" if name.startswith("acceleration") else "y"
        return (f"{what} and its forward derivative along m directions (dq, dq_dot, dparameters); the "
                f"excitation table gets no tangent")
    if name == "tangent_step_zhai":
        return "One Zhai step of the carry and of its tangent [dq; dq_dot; da_prev] (m columns)"
    return (f"{name.rsplit('_', 1)[1]} tangent Zhai steps per sample, {integrators.SAMPLES_PER_CHUNK} samples: "
            f"rows [time; q; q_dot; y] and their tangents [dq; dq_dot; dy], m columns per sample")


def _c_header(manifest: dict, library: str = "main") -> str:
    """A comment block documenting every function's argument order and units (PyDy-style). Names, shapes and
    units only: the prose (docs, the source digest) is in the manifest, so the C depends on the equations alone."""
    lines = [f"/* tmdyn generated model: {manifest['variant']}", f" * {manifest['description']}",
             f" * CasADi {manifest['casadi_version']} (the symbolic sources' digest is in manifest.json)",
             " *", " * states q (in order):"]
    lines += [f" *   {i:3d} {s['name']} [{s['unit']}]" for i, s in enumerate(manifest["states"])]
    lines += [" * parameters (in order):"]
    lines += [f" *   {i:3d} {p['name']} [{p['unit']}]" for i, p in enumerate(manifest["parameters"])]
    lines += [" *   then the excitation table (if any)"
              + (", the lookup tables" if manifest.get("lookup_tables") else "")
              + " and the time step [s] (manifest parameter_vector)"]
    lines += [" * outputs y (offset, size):"]
    lines += [f" *   {o['offset']:3d} {o['size']:3d} {o['name']} [{o['unit']}]" for o in manifest["outputs"]]
    lines += [" * functions:"]
    for name, e in manifest["functions"].items():
        if (e["kind"] in ("chunk", "sensitivity") and e.get("decimation", 1) != 1) or not e.get("compiled", True):
            continue
        if e.get("library", "main") != library:
            continue
        sig_in = ", ".join(f"{a['name']}{a['shape']}" for a in e["inputs"])
        sig_out = ", ".join(f"{a['name']}{a['shape']}" for a in e["outputs"])
        lines.append(f" *   {name}({sig_in}) -> ({sig_out})")
    if library == "main":
        lines.append(" *   chunk_<method>_<d> for every d in the manifest: same signature as chunk_<method>_1")
    else:
        lines.append(" *   tangent_chunk_zhai_<d> for every d in the manifest: same signature as tangent_chunk_zhai_1")
        if manifest["sensitivity"]["code"] == "lanes":
            lines.append(" *   all written by symbolic/codegen/lane_tangent.py (vector forward mode: the m "
                         "directions in one vector")
            lines.append(" *   of doubles); runtime/compiler.py adds its VECTOR_FLAGS where the CPU has them")
    lines.append(f" *   not compiled (serialized only): {', '.join(VM_ONLY)}; derived at load time: "
                 f"{', '.join(DERIVED)}")
    lines.append(" */")
    return "\n".join(lines) + "\n"


def write_variant(variant: str, out_root: Path = generated.GENERATED_DIR) -> Path:
    manifest, functions, extra_c = build_variant(variant)
    out_root.mkdir(parents=True, exist_ok=True)
    # CasADi refuses an output prefix that contains "<name>.c", which ".<variant>.<random>" would
    # do whenever the random part starts with "c"; keep a separator other than "." after the name.
    tmp = Path(tempfile.mkdtemp(prefix=f".tmp-{variant}-", dir=out_root))
    tmp.chmod(0o755)
    try:
        for library, c_name in (("main", f"{variant}.c"), ("sensitivity", f"{variant}_sensitivity.c")):
            cg = ca.CodeGenerator(c_name, {"with_header": False})
            added = 0
            for f in functions:
                entry = manifest["functions"].get(f.name(), {})
                if f.name() not in VM_ONLY and entry.get("library", "main") == library \
                        and entry.get("code", "casadi") == "casadi":
                    cg.add(f)
                    added += 1
            c_path = tmp / c_name
            casadi_c = ""
            if added:
                cg.generate(str(tmp) + os.sep)
                casadi_c = c_path.read_text()
            c_path.write_text(_c_header(manifest, library) + casadi_c + extra_c.get(library, ""))
        bundle = ca.StringSerializer()
        for f in functions:
            bundle.pack(f)
        # mtime=0 keeps the gzip header, and so the bytes, deterministic.
        (tmp / generated.BUNDLE_NAME).write_bytes(gzip.compress(bundle.encode().encode(), 9, mtime=0))
        manifest["bundle_order"] = [f.name() for f in functions]
        manifest["files"] = {p.relative_to(tmp).as_posix(): generated.sha256_file(p)
                             for p in sorted(tmp.rglob("*")) if p.is_file()}
        (tmp / generated.MANIFEST_NAME).write_text(generated.dump_json(manifest))
        target = out_root / variant
        backup = out_root / f".{variant}.old"
        if backup.exists():
            shutil.rmtree(backup)
        if target.exists():
            target.rename(backup)
        tmp.rename(target)
        if backup.exists():
            shutil.rmtree(backup)
        return target
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def staleness(variant: str) -> str | None:
    """Why a variant must be regenerated, or None if it is up to date."""
    vdir = generated.variant_dir(variant)
    if not (vdir / generated.MANIFEST_NAME).is_file():
        return "missing (no manifest)"
    manifest = generated.read_manifest(variant)
    if generated.sources_changed(manifest):
        return "stale: the symbolic sources it was built from changed since it was generated"
    for key in ("structure", "codegen"):
        if manifest.get(key, {}) != VARIANTS[variant].get(key, {}):
            return f"stale: {key} {manifest.get(key)} != {VARIANTS[variant].get(key)}"
    bad = generated.stale_files(variant)
    if bad:
        return f"stale: files differ from the manifest: {', '.join(bad)}"
    return None


def run(variants: list[str] | None = None, check: bool = False, force: bool = False,
        out=sys.stdout) -> int:
    names = variants or sorted(VARIANTS)
    unknown = [v for v in names if v not in VARIANTS]
    if unknown:
        print(f"tmdyn generate: unknown variant(s) {unknown}; known: {sorted(VARIANTS)}", file=sys.stderr)
        return 2
    status = 0
    for variant in names:
        reason = staleness(variant)
        if check:
            if reason:
                print(f"{variant}: {reason} (run `tmdyn generate`)", file=out)
                status = 1
            else:
                print(f"{variant}: up to date", file=out)
            continue
        if reason is None and not force and \
                generated.read_manifest(variant).get("casadi_version") == ca.__version__:
            print(f"{variant}: up to date", file=out)
            continue
        path = write_variant(variant)
        print(f"{variant}: generated {path.relative_to(generated.GENERATED_DIR.parent)}", file=out)
    return status
