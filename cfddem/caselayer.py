"""Every edit of an OpenFOAM dictionary in the project, through foamlib.

A case's tracked dictionaries are templates that a run never changes. What a preset, the
geometry or a sweep sets goes to a generated, git-ignored file beside the dictionary,
``<name>.preset``, which the dictionary includes as its last line::

    #includeIfPresent "couplingProperties.preset"

OpenFOAM reads the template and then the included entries over it: a repeated sub-dictionary
is merged into the earlier one, a repeated keyword replaces the earlier value. ``clean``
(called by ``Allclean``) removes the generated files, which returns the case to its committed
state.

:func:`set_entry` writes to that generated file when the dictionary includes one (a
sub-dictionary value is then merged, as OpenFOAM merges it) and edits the file itself, in
place with its comments and ``$macros`` kept, when it does not: the copies that tests, bench
and the sweep make, and generated files such as a copied ``0/``. A file tracked by git and
without the include is refused. :func:`read` gives the merged dictionary, what the solver reads.

Commands (``python -m cfddem.caselayer``)::

    set FILE ENTRY VALUE [ENTRY VALUE ...]   # a/b/c entries; VALUE in OpenFOAM syntax
    preset --case DIR NAME [NAME ...]        # clean, then apply presets/NAME in turn
    clean --case DIR                         # remove the generated files
    remove FILE ENTRY [ENTRY ...]            # (not in a tracked file)
    get FILE ENTRY                           # the merged value, in OpenFOAM syntax

A preset is an OpenFOAM dictionary of blocks, one per case file, each holding the entries to
set in that file: ``"constant/couplingProperties" { dem { variables { alphaIn 0.12; } } }``.
"""
from __future__ import annotations

import argparse
import subprocess
import sys
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

PROJECT = Path(__file__).resolve().parents[1]
SUFFIX = ".preset"
INCLUDE = "#includeIfPresent"


def _foamfile(path: Path):
    from foamlib import FoamFile
    return FoamFile(path)


def parse_value(text: str, key: str = "value") -> Any:
    """OpenFOAM value text (``uniform (0 0 1)``, ``{ type X; }``, ``(1 1 8)``) as foamlib's
    Python value; ``key`` gives the context (in a field file ``value`` keeps ``uniform``)."""
    from foamlib import FoamFile
    try:
        return FoamFile.loads(f"{key} {text};")[key]
    except Exception as e:
        raise ValueError(f"not an OpenFOAM value for {key}: {text!r} ({e})") from None


def _value(value: Any, key: str) -> Any:
    return parse_value(value, key) if isinstance(value, str) else value


def to_text(value: Any) -> str:
    """A value as OpenFOAM dictionary text (what foamlib writes)."""
    from foamlib import FoamFile
    text = FoamFile.dumps({"v": value}).decode()
    return text.split(" v ", 1)[1].rstrip().rstrip(";") if " v " in text else text


def nested(entry: str, value: Any) -> dict[str, Any]:
    """a/b/c, v -> {a: {b: {c: v}}}."""
    keys = entry.split("/")
    out: Any = value
    for k in reversed(keys):
        out = {k: out}
    return out


def flatten(d: Mapping[str, Any], prefix: str = "") -> Iterator[tuple[str, Any]]:
    """Nested dictionary -> (a/b/c, value) pairs, in order (an empty dictionary is a value)."""
    for k, v in d.items():
        path = f"{prefix}/{k}" if prefix else str(k)
        if isinstance(v, Mapping) and v:
            yield from flatten(v, path)
        else:
            yield path, v


def merge(base: dict[str, Any], over: Mapping[str, Any]) -> dict[str, Any]:
    """OpenFOAM's default merge: a sub-dictionary into a sub-dictionary, anything else replaces."""
    for k, v in over.items():
        if isinstance(v, Mapping) and isinstance(base.get(k), Mapping):
            base[k] = merge(dict(base[k]), v)
        else:
            base[k] = dict(v) if isinstance(v, Mapping) else v
    return base


def layer_of(file: Path) -> Path:
    """The generated file a dictionary includes: <name>.preset beside it."""
    return file.with_name(file.name + SUFFIX)


def includes_layer(file: Path) -> bool:
    """Whether the dictionary ends with #includeIfPresent "<name>.preset"."""
    f = _foamfile(file)
    keys = list(f.keys())
    if not keys or keys[-1] != INCLUDE:
        return False
    return str(f.getall(INCLUDE)[-1]).strip('"') == layer_of(file).name


def _plain(d: Mapping[str, Any]) -> dict[str, Any]:
    return {k: (_plain(v) if isinstance(v, Mapping) else v) for k, v in d.items()
            if k != "FoamFile"}


def read(file: str | Path) -> dict[str, Any]:
    """The dictionary as the solver reads it: the file, with each file it #include's (or
    #includeIfPresent's, where present) merged at its place."""
    file = Path(file)
    if not file.is_file():
        raise FileNotFoundError(f"no such dictionary: {file}")
    f = _foamfile(file)
    out: dict[str, Any] = {}
    for k in f.keys():
        if k is None or k == "FoamFile":
            continue
        if k.startswith("#include"):
            for name in f.getall(k):
                inc = file.parent / str(name).strip('"')
                if inc.is_file():
                    merge(out, read(inc))
                elif k == "#include":
                    raise FileNotFoundError(f"{file}: #include {name}: no such file {inc}")
            continue
        v = f[k]
        merge(out, {k: _plain(v) if isinstance(v, Mapping) else v})
    return out


def get(file: str | Path, entry: str) -> Any:
    """Entry a/b/c of the merged dictionary; KeyError naming the file and the entry."""
    d: Any = read(file)
    for k in entry.split("/"):
        if not isinstance(d, Mapping) or k not in d:
            raise KeyError(f"{file}: no entry {entry}")
        d = d[k]
    return d


def _tracked(file: Path) -> bool:
    try:
        rel = file.resolve().relative_to(PROJECT)
    except ValueError:
        return False
    return subprocess.run(["git", "-C", str(PROJECT), "ls-files", "--error-unmatch", str(rel)],
                          capture_output=True).returncode == 0


def _write_layer(file: Path, values: Mapping[str, Any]) -> None:
    layer = layer_of(file)
    merged = merge(read(layer) if layer.is_file() else {}, values)
    layer.unlink(missing_ok=True)
    with _foamfile(layer) as f:
        for k, v in merged.items():
            f[k] = v


def _set_in_place(file: Path, entry: str, value: Any) -> None:
    keys = entry.split("/")
    f = _foamfile(file)
    for n in range(len(keys) - 1, 0, -1):      # the deepest parent that exists
        try:
            parent = f[tuple(keys[:n])] if n > 1 else f[keys[0]]
        except KeyError:
            continue
        if not hasattr(parent, "keys"):
            raise ValueError(f"{file}: {'/'.join(keys[:n])} is not a dictionary, "
                             f"cannot set {entry}")
        rest = keys[n:]
        f[tuple(keys[:n + 1])] = nested("/".join(rest[1:]), value) if len(rest) > 1 else value
        return
    f[keys[0]] = nested("/".join(keys[1:]), value) if len(keys) > 1 else value


def set_entries(file: str | Path, values: Mapping[str, Any]) -> None:
    """Set entries {a/b/c: value} (value: Python or OpenFOAM text) of a dictionary: in its
    generated <name>.preset where it includes one, else in place (not in a tracked file)."""
    file = Path(file)
    if not file.is_file():
        raise FileNotFoundError(f"no such dictionary: {file}")
    parsed = {e: _value(v, e.rsplit("/", 1)[-1]) for e, v in values.items()}
    if includes_layer(file):
        layer: dict[str, Any] = {}
        for e, v in parsed.items():
            merge(layer, nested(e, v))
        _write_layer(file, layer)
        return
    if _tracked(file):
        raise ValueError(f"{file} is tracked and has no '{INCLUDE} \"{layer_of(file).name}\"' "
                         f"as its last line: a run may not change it (cannot set "
                         f"{', '.join(values)})")
    for e, v in parsed.items():
        _set_in_place(file, e, v)


def set_entry(file: str | Path, entry: str, value: Any) -> None:
    set_entries(file, {entry: value})


def remove_entry(file: str | Path, entry: str) -> None:
    """Remove entry a/b/c from a dictionary (in place; not a tracked file) and its layer."""
    file = Path(file)
    if _tracked(file):
        raise ValueError(f"{file} is tracked: a run may not change it (cannot remove {entry})")
    for f in (file, layer_of(file)):
        if f.is_file():
            ff = _foamfile(f)
            keys = tuple(entry.split("/"))
            try:
                del ff[keys if len(keys) > 1 else keys[0]]
            except KeyError:
                if f == file:
                    raise KeyError(f"{file}: no entry {entry}") from None


def read_preset(path: Path) -> dict[str, Any]:
    """A preset dictionary: {file or other block name: {entries}} (quotes stripped)."""
    if not path.is_file():
        raise FileNotFoundError(f"no such preset: {path}")
    out = {}
    for k, v in _plain(_foamfile(path).as_dict()).items():
        if k is not None:
            out[str(k).strip('"')] = v
    return out


def preset_path(case: Path, preset: str) -> Path:
    """presets/<preset> of the case, or a preset file given by its path."""
    p = Path(preset)
    if p.is_file():
        return p
    p = case / "presets" / preset
    if not p.is_file():
        folder = case / "presets"
        have = sorted(x.name for x in folder.glob("*")) if folder.is_dir() else []
        raise FileNotFoundError(f"preset '{preset}' not found in {folder} "
                                f"(have: {' '.join(have) or 'none'})")
    return p


def apply_preset(case: Path, blocks: Mapping[str, Any], source: str = "preset",
                 verbose: bool = True) -> None:
    """Set each file block's entries in that file of the case (in its generated layer)."""
    for file, block in blocks.items():
        target = case / file
        if not isinstance(block, Mapping):
            raise ValueError(f"{source}: entry '{file}' must be a dictionary of entries to set")
        if not target.is_file():
            raise FileNotFoundError(f"{source} names {file}, which {case} does not have")
        if not includes_layer(target):
            raise ValueError(f"{source}: {target} does not end with {INCLUDE} "
                             f"\"{layer_of(target).name}\": a preset cannot set it")
        values = dict(flatten(block))
        set_entries(target, values)
        if verbose:
            for e, v in values.items():
                print(f"  {file}: {e} = {to_text(v)}")


def clean(case: Path) -> list[Path]:
    """Remove the generated <name>.preset files of a case (those beside their dictionary)."""
    gone = []
    for p in sorted(case.rglob("*" + SUFFIX)):
        if p.is_file() and p.with_name(p.name[:-len(SUFFIX)]).is_file():
            p.unlink()
            gone.append(p)
    return gone


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cfddem.caselayer", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("set", help="set entries of a dictionary (its layer where it has one)")
    s.add_argument("file")
    s.add_argument("pairs", nargs="+", metavar="ENTRY VALUE")
    p = sub.add_parser("preset", help="clean the case's layer, then apply presets in turn")
    p.add_argument("--case", default=".")
    p.add_argument("names", nargs="+")
    r = sub.add_parser("remove", help="remove entries of a dictionary (not a tracked file)")
    r.add_argument("file")
    r.add_argument("entries", nargs="+", metavar="ENTRY")
    c = sub.add_parser("clean", help="remove the generated files")
    c.add_argument("--case", default=".")
    g = sub.add_parser("get", help="print an entry of the merged dictionary")
    g.add_argument("file")
    g.add_argument("entry")
    args = ap.parse_args(argv)
    try:
        if args.cmd == "set":
            if len(args.pairs) % 2:
                raise ValueError(f"set {args.file}: entries and values must come in pairs")
            set_entries(args.file, dict(zip(args.pairs[::2], args.pairs[1::2])))
        elif args.cmd == "preset":
            case = Path(args.case)
            clean(case)
            for name in args.names:
                path = preset_path(case, name)
                print(f"preset {path.name}:")
                apply_preset(case, read_preset(path), source=str(path))
        elif args.cmd == "remove":
            for entry in args.entries:
                remove_entry(args.file, entry)
        elif args.cmd == "clean":
            clean(Path(args.case))
        else:
            print(to_text(get(args.file, args.entry)))
    except (FileNotFoundError, KeyError, ValueError) as e:
        print(f"caselayer: {e.args[0] if isinstance(e, KeyError) else e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
