"""The client side of scripts/cluster_sweep.py: where finished cells and shared renders are
kept (docs/cli.md §4), so a study run again does only what is missing.

Results, under the sweep's --out:
  runs/<name>/...            the cell's run directory, as `bvhsim sweep` writes it
  cells/<key>/row.json       the cell's record (its table row), as `bvhsim sweep` writes it
  cells/<key>/manifest.json  sha256 and size of every file above, written last
A cell counts as done only when its manifest is there and every file it lists has that size
and checksum; anything else (a run cut short, a truncated or altered file) is run again.

Shared renders (references, LOD bias renders), under the sweep's --cache-dir beside bvhsim's
own cache files: shared/<id>.json lists the cache files of one shared id with their checksums,
so the next run can hand them to the workers instead of rendering them again.

Reads and writes only the files named above, for scripts/cluster_sweep.py.
"""
import hashlib
import json
import os

from atomic_output import staged_directory, write_bytes

FORMAT = 1


def sha256(data):
    return hashlib.sha256(data).hexdigest()


def write_atomically(path, data):
    """Writes bytes through PATH.partial and a rename (atomic_output): a reader sees all or
    nothing, and a failed write leaves no partial file."""
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    write_bytes(path, data)


def entries_of(files):
    """{relative path: bytes} -> {relative path: {sha256, bytes}}."""
    return {rel: {"sha256": sha256(data), "bytes": len(data)}
            for rel, data in sorted(files.items())}


def verified(root, entries):
    """Whether every listed file under root has its size and checksum."""
    for rel, entry in entries.items():
        path = os.path.join(root, rel)
        try:
            if os.path.getsize(path) != entry["bytes"]:
                return False
            with open(path, "rb") as f:
                if sha256(f.read()) != entry["sha256"]:
                    return False
        except (OSError, KeyError, TypeError):
            return False
    return True


def read_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def safe_relative(rel, prefix):
    """A worker's file name, accepted only inside `prefix` (no absolute paths, no '..')."""
    norm = os.path.normpath(rel)
    if os.path.isabs(rel) or norm.startswith("..") or not (norm + "/").startswith(prefix + "/"):
        raise ValueError(f"unexpected file {rel!r} in a cell's result")
    return norm


class ResultStore:
    """Finished cells under a sweep's output directory."""

    def __init__(self, out):
        self.out = out

    def manifest_path(self, key):
        return os.path.join(self.out, "cells", key, "manifest.json")

    def is_done(self, cell):
        manifest = read_json(self.manifest_path(cell["key"]))
        if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
            return False
        if manifest.get("key") != cell["key"] or not isinstance(manifest.get("files"), dict):
            return False
        record = f"cells/{cell['key']}/row.json"
        if record not in manifest["files"]:
            return False
        return verified(self.out, manifest["files"])

    def store(self, cell, files):
        """Writes a cell's files ({relative path: bytes}): the run directory swapped in whole,
        then the record, then the manifest."""
        key, run_dir = cell["key"], cell["run_dir"]
        record = f"cells/{key}/row.json"
        if record not in files:
            raise ValueError(f"cell {key}: its result has no record")
        runs = {safe_relative(rel, run_dir): data for rel, data in files.items() if rel != record}
        manifest = self.manifest_path(key)
        if os.path.exists(manifest):
            os.remove(manifest)
        self._swap_in(run_dir, runs)
        write_atomically(os.path.join(self.out, record), files[record])
        body = {"format": FORMAT, "key": key, "files": entries_of(files)}
        write_atomically(manifest, (json.dumps(body, indent=2) + "\n").encode())

    def _swap_in(self, run_dir, runs):
        """The run directory, staged and put in place whole (a failure leaves no staging)."""
        with staged_directory(os.path.join(self.out, run_dir), None) as staging:
            for rel, data in runs.items():
                path = os.path.join(staging, os.path.relpath(rel, run_dir))
                os.makedirs(os.path.dirname(path), exist_ok=True)
                write_bytes(path, data)


class SharedStore:
    """Shared renders (bvhsim cache files) by shared id, under the sweep's cache directory."""

    def __init__(self, cache_dir):
        self.cache_dir = cache_dir

    def index_path(self, shared_id):
        return os.path.join(self.cache_dir, "shared", f"{shared_id}.json")

    def load(self, shared_id):
        """{cache file name: bytes}, or None unless every file is there and intact."""
        index = read_json(self.index_path(shared_id))
        if not isinstance(index, dict) or not isinstance(index.get("files"), dict):
            return None
        if not index["files"] or not verified(self.cache_dir, index["files"]):
            return None
        files = {}
        for name in index["files"]:
            with open(os.path.join(self.cache_dir, name), "rb") as f:
                files[name] = f.read()
        return files

    def store(self, shared_id, files):
        """Writes the cache files (each whole) and then their index."""
        for name, data in files.items():
            if os.path.basename(name) != name or name.startswith("."):
                raise ValueError(f"unexpected cache file name {name!r}")
            write_atomically(os.path.join(self.cache_dir, name), data)
        body = {"format": FORMAT, "id": shared_id, "files": entries_of(files)}
        write_atomically(self.index_path(shared_id), (json.dumps(body, indent=2) + "\n").encode())
