"""File mutations for fuzz_scenes.py: the mesh and particle files a scene
names, copied and damaged (truncated, lines shuffled, deleted or repeated,
bytes corrupted, emptied), and the scene pointed at the damaged copy."""

import os

FILE_ENTRIES = ("Mesh file", "File")


def referenced_file(line, scene_dir, mesh_dir):
    """The (entry, absolute path) a 'set Mesh file' or Particles 'set File'
    line names, or None. Meshes are found as the program finds them: next
    to the scene, then in the build's mesh directory."""
    stripped = line.strip()
    if not stripped.startswith("set ") or "=" not in stripped:
        return None
    head, value = stripped[4:].split("=", 1)
    entry, value = head.strip(), value.strip()
    if entry not in FILE_ENTRIES or not value:
        return None
    for base in (scene_dir, mesh_dir):
        path = os.path.normpath(os.path.join(base, value))
        if os.path.isfile(path):
            return entry, path
    return None


def absolute_references(lines, scene_dir, mesh_dir):
    """The scene with every file it names as an absolute path (the case is
    written elsewhere)."""
    lines = list(lines)
    for i, line in enumerate(lines):
        found = referenced_file(line, scene_dir, mesh_dir)
        if found:
            indent = line[:len(line) - len(line.lstrip())]
            lines[i] = "%sset %s = %s" % (indent, found[0], found[1])
    return lines


def damage(data, rng):
    """One random damage of a file's bytes (a new bytes object)."""
    kind = rng.choice(["truncate", "shuffle", "delete", "repeat", "bytes",
                       "bytes", "empty"])
    text_lines = data.split(b"\n")
    if kind == "truncate" and data:
        return data[:rng.randrange(len(data))]
    if kind == "shuffle" and len(text_lines) > 2:
        body = text_lines[1:]
        rng.shuffle(body)
        return b"\n".join(text_lines[:1] + body)
    if kind == "delete" and text_lines:
        del text_lines[rng.randrange(len(text_lines))]
        return b"\n".join(text_lines)
    if kind == "repeat" and text_lines:
        i = rng.randrange(len(text_lines))
        text_lines.insert(i, text_lines[i])
        return b"\n".join(text_lines)
    if kind == "empty" or not data:
        return b""
    damaged = bytearray(data)
    for _ in range(rng.randint(1, 8)):
        damaged[rng.randrange(len(damaged))] = rng.randrange(256)
    return bytes(damaged)


def mutate_file(lines, work, case, rng):
    """Damages a copy of one of the files the scene names (as absolute
    paths, after absolute_references) and points the scene at it; the lines
    unchanged when the scene names none (any more: a line mutation may have
    removed it)."""
    named = [i for i, l in enumerate(lines)
             if referenced_file(l, "/", "/") is not None]
    if not named:
        return lines
    i = rng.choice(named)
    entry, source = referenced_file(lines[i], "/", "/")
    with open(source, "rb") as f:
        data = f.read()
    target = os.path.join(work, "case_%03d_%s" % (case,
                                                 os.path.basename(source)))
    with open(target, "wb") as f:
        f.write(damage(data, rng))
    lines = list(lines)
    indent = lines[i][:len(lines[i]) - len(lines[i].lstrip())]
    lines[i] = "%sset %s = %s" % (indent, entry, target)
    return lines
