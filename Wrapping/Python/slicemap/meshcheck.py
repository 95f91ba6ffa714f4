"""Structural checks of mesh files before VTK's readers see them.

VTK 9.1's PLY reader frees invalid pointers (the process aborts) on a
truncated file, its STL reader silently returns part of a truncated binary
file, its OBJ reader reads 'nan' and 'inf' coordinates as other numbers, and
its glTF reader crashes (SIGSEGV) on a buffer file that is missing or shorter
than the JSON says, and reads a short data: URI as zeros, and its XML readers
abort (std::bad_alloc) on a piece that declares absurd counts. These checks walk the file's declared structure and raise MeshCheckError
naming what is wrong, so the readers only ever get files whose sizes and counts
are consistent. They read the file once and keep no copy of it beyond that.
"""
import base64
import json
import os
import re
import struct
from urllib.parse import unquote

import numpy

PLY_TYPES = {
    "char": "b", "int8": "b", "uchar": "B", "uint8": "B",
    "short": "h", "int16": "h", "ushort": "H", "uint16": "H",
    "int": "i", "int32": "i", "uint": "I", "uint32": "I",
    "float": "f", "float32": "f", "double": "d", "float64": "d",
}


class MeshCheckError(ValueError):
    """The file's structure is inconsistent (truncated, garbage, bad counts)."""


def check_file(path, ext):
    """Check `path` (a mesh file of extension `ext`) where its format is fragile."""
    if ext == ".ply":
        with open(path, "rb") as f:
            check_ply(f.read())
    elif ext == ".stl":
        with open(path, "rb") as f:
            check_stl(f.read())
    elif ext == ".obj":
        with open(path, "rb") as f:
            check_obj(f.read())
    elif ext in (".vtp", ".vtu", ".vtm"):
        check_vtk_xml(path)
    elif ext in (".gltf", ".glb"):
        with open(path, "rb") as f:
            (check_glb if ext == ".glb" else check_gltf)(f.read(), os.path.dirname(path))


_NUMBER = rb"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
# a vertex line that does not start with three numbers (nan, inf, words, too few)
_BAD_VERTEX = re.compile(rb"^v[ \t](?![ \t]*%s[ \t]+%s[ \t]+%s(?:[ \t\r]|$))" % ((_NUMBER,) * 3),
                         re.MULTILINE)


def check_obj(data):
    """Every vertex ('v x y z') must start with three numbers; VTK's reader turns
    words it cannot parse (nan, inf) into other values without a word."""
    bad = _BAD_VERTEX.search(data)
    if bad:
        number = data.count(b"\n", 0, bad.start()) + 1
        end = data.find(b"\n", bad.start())
        text = data[bad.start():end if end >= 0 else len(data)].decode("latin-1").strip()[:60]
        raise MeshCheckError(f"line {number}: '{text}' is not a vertex of three finite "
                             "numbers (NaN or infinite coordinates are refused)")


def check_stl(data):
    """A binary STL must hold the 50 bytes of each triangle its header declares."""
    stripped = data.lstrip()
    head = stripped[:512]
    looks_ascii = head[:5].lower() == b"solid" and all(
        32 <= c < 127 or c in (9, 10, 13) for c in head)
    if len(data) >= 84:
        (count,) = struct.unpack_from("<I", data, 80)
        expected = 84 + 50 * count
        if len(data) >= expected and not (looks_ascii and b"facet" in head):
            return
        if not looks_ascii:
            raise MeshCheckError(
                f"binary STL declares {count} triangles ({expected} bytes) but the file has "
                f"{len(data)} bytes: truncated or not an STL file")
    if not looks_ascii:
        raise MeshCheckError(
            f"not an STL file: {len(data)} bytes, neither ASCII ('solid ...') nor a binary "
            "STL (84-byte header and 50 bytes a triangle)")


def _parse_ply_header(data):
    end = data.find(b"end_header")
    if not data.startswith(b"ply") or end < 0:
        raise MeshCheckError("not a PLY file: it must start with 'ply' and have 'end_header'")
    newline = data.find(b"\n", end)
    body = len(data) if newline < 0 else newline + 1
    fmt = None
    elements = []  # (name, count, [(kind, type, count type)])
    for number, raw in enumerate(data[:end].decode("latin-1").splitlines(), 1):
        words = raw.split()
        if not words or words[0] in ("ply", "comment", "obj_info"):
            continue
        if words[0] == "format":
            if len(words) < 2 or words[1] not in (
                    "ascii", "binary_little_endian", "binary_big_endian"):
                raise MeshCheckError(f"PLY header line {number}: unknown format '{raw.strip()}'")
            fmt = words[1]
        elif words[0] == "element":
            if len(words) != 3 or not words[2].isdigit():
                raise MeshCheckError(f"PLY header line {number}: bad element '{raw.strip()}'")
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property":
            if not elements:
                raise MeshCheckError(f"PLY header line {number}: property before any element")
            if len(words) == 5 and words[1] == "list" and words[2] in PLY_TYPES \
                    and words[3] in PLY_TYPES:
                elements[-1][2].append(("list", PLY_TYPES[words[3]], PLY_TYPES[words[2]]))
            elif len(words) == 3 and words[1] in PLY_TYPES:
                elements[-1][2].append(("scalar", PLY_TYPES[words[1]], None))
            else:
                raise MeshCheckError(f"PLY header line {number}: bad property '{raw.strip()}'")
        else:
            raise MeshCheckError(f"PLY header line {number}: unknown keyword '{words[0]}'")
    if fmt is None:
        raise MeshCheckError("PLY header has no 'format' line")
    return fmt, elements, body


def check_ply(data):
    """Every element the PLY header declares must be present in full."""
    fmt, elements, pos = _parse_ply_header(data)
    if fmt == "ascii":
        _check_ply_ascii(data[pos:], elements)
        return
    order = "<" if fmt == "binary_little_endian" else ">"
    for name, count, props in elements:
        if all(kind == "scalar" for kind, _, _ in props):
            size = struct.calcsize(order + "".join(t for _, t, _ in props)) * count
            if pos + size > len(data):
                raise MeshCheckError(
                    f"PLY element '{name}' needs {size} bytes for {count} items but only "
                    f"{len(data) - pos} remain: the file is truncated")
            pos += size
            continue
        pos = _walk_binary_lists(data, pos, order, name, count, props)


def _walk_binary_lists(data, pos, order, name, count, props):
    # Fast path: every item's lists as long as the first item's (triangle meshes).
    sizes = []
    start = pos
    try:
        for kind, item, ctype in props:
            if kind == "scalar":
                sizes.append(struct.calcsize(item))
                pos += sizes[-1]
            else:
                (n,) = struct.unpack_from(order + ctype, data, pos)
                sizes.append((ctype, n, item))
                pos += struct.calcsize(ctype) + n * struct.calcsize(item)
    except struct.error:
        if count == 0:
            return start
        raise MeshCheckError(f"PLY element '{name}' is truncated after its first item")
    stride = pos - start
    if count == 0:
        return start
    if stride > 0 and start + stride * count <= len(data):
        uniform = True
        offset = 0
        for size in sizes:
            if isinstance(size, int):
                offset += size
                continue
            ctype, n, item = size
            view = numpy.frombuffer(data, dtype=numpy.dtype(order + ctype), count=count,
                                    offset=start + offset) if stride == struct.calcsize(ctype) \
                else numpy.ndarray((count,), numpy.dtype(order + ctype), data, start + offset,
                                   (stride,))
            if not numpy.all(view == n):
                uniform = False
                break
            offset += struct.calcsize(ctype) + n * struct.calcsize(item)
        if uniform:
            return start + stride * count
    pos = start
    for index in range(count):
        for kind, item, ctype in props:
            try:
                if kind == "scalar":
                    pos += struct.calcsize(item)
                else:
                    (n,) = struct.unpack_from(order + ctype, data, pos)
                    if n < 0:
                        raise MeshCheckError(
                            f"PLY element '{name}' item {index} has a negative list length {n}")
                    pos += struct.calcsize(ctype) + n * struct.calcsize(item)
            except struct.error:
                pos = len(data) + 1
            if pos > len(data):
                raise MeshCheckError(
                    f"PLY element '{name}' ends at item {index} of {count}: the file is truncated")
    return pos


def _check_ply_ascii(body, elements):
    """Enough lines, each with as many values as the header's properties need
    (VTK's ASCII reader reads past the end of short lines and files)."""
    lines = [line for line in body.split(b"\n") if line.strip()]
    position = 0
    for name, count, props in elements:
        if position + count > len(lines):
            raise MeshCheckError(
                f"PLY element '{name}' ends at item {len(lines) - position} of {count}: the "
                "file is truncated")
        items = lines[position:position + count]
        position += count
        if all(kind == "scalar" for kind, _, _ in props):
            need = len(props)
            short = next((i for i, line in enumerate(items) if len(line.split()) < need), None)
            if short is not None:
                raise MeshCheckError(
                    f"PLY element '{name}' item {short} has fewer than {need} values")
            continue
        for index, line in enumerate(items):
            words = line.split()
            need = 0
            try:
                for kind, _, _ in props:
                    if kind == "scalar":
                        need += 1
                    else:
                        n = int(words[need])
                        if n < 0:
                            raise ValueError
                        need += 1 + n
            except (IndexError, ValueError):
                need = -1
            if need < 0 or len(words) < need:
                raise MeshCheckError(
                    f"PLY element '{name}' item {index}: '{line.decode('latin-1').strip()[:60]}' "
                    "does not match the header's properties")


# zlib (deflate) packs at most 1032 bytes into one: no value takes less
DEFLATE_MOST = 1032
_PIECE = re.compile(rb"<Piece\b([^>]*)>")
_COUNT = re.compile(rb'\bNumberOf(\w+)\s*=\s*"\s*(\d+)\s*"')
_PIECE_FILE = re.compile(rb'<DataSet\b[^>]*\bfile\s*=\s*"([^"]*)"')


def check_vtk_xml(path):
    """The counts each <Piece> of a VTK XML file (.vtp, .vtu; a .vtm's piece
    files) declares must fit the file: a point is 3 values, anything else at
    least one, and no value takes less than 1/DEFLATE_MOST of a byte."""
    with open(path, "rb") as f:
        data = f.read()
    head = data[:data.find(b"<AppendedData")] if b"<AppendedData" in data else data
    for attributes in _PIECE.findall(head):
        for what, count in _COUNT.findall(attributes):
            values = int(count) * (3 if what == b"Points" else 1)
            if values > len(data) * DEFLATE_MOST:
                raise MeshCheckError(
                    f"a piece declares {int(count)} {what.decode().lower()}, more than the "
                    f"file's {len(data)} bytes can possibly hold (even compressed)")
    for name in _PIECE_FILE.findall(head):
        piece = os.path.join(os.path.dirname(path), name.decode("utf-8", "replace"))
        if piece.lower().endswith((".vtp", ".vtu")) and os.path.isfile(piece):
            try:
                check_vtk_xml(piece)
            except MeshCheckError as error:
                raise MeshCheckError(f"its piece {name.decode('utf-8', 'replace')}: {error}")


GLTF_COMPONENT_BYTES = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
GLTF_TYPE_COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9,
                        "MAT4": 16}


def check_glb(data, folder):
    """A binary glTF: the 12-byte header's length is the file's, its JSON chunk
    is whole, and the JSON's buffers fit the BIN chunk or their files."""
    if len(data) < 20 or data[:4] != b"glTF":
        raise MeshCheckError("not a binary glTF file: it must start with 'glTF'")
    version, length = struct.unpack_from("<II", data, 4)
    if version != 2:
        raise MeshCheckError(f"binary glTF version {version}; only version 2 is read")
    if length != len(data):
        raise MeshCheckError(f"the header says {length} bytes but the file has {len(data)}: "
                             "truncated or not a glTF file")
    json_length, kind = struct.unpack_from("<I4s", data, 12)
    if kind != b"JSON" or 20 + json_length > len(data):
        raise MeshCheckError("the first chunk is not a whole JSON chunk")
    binary, position = None, 20 + json_length
    if position + 8 <= len(data):
        bin_length, kind = struct.unpack_from("<I4s", data, position)
        if kind == b"BIN\0":
            binary = data[position + 8:position + 8 + bin_length]
    check_gltf(data[20:position], folder, binary)


def _gltf_list(document, key):
    value = document.get(key, [])
    if not isinstance(value, list) or not all(isinstance(item, dict) for item in value):
        raise MeshCheckError(f"'{key}' is not a list of objects")
    return value


def _gltf_size(item, key, what):
    value = item.get(key, 0)
    if not isinstance(value, int) or isinstance(value, bool) or value < 0:
        raise MeshCheckError(f"{what}: {key} {value!r} is not a byte count")
    return value


def _gltf_buffer_size(index, buffer, folder, binary):
    """The bytes that buffer `index` really has (its file, its data: URI or the
    GLB's BIN chunk)."""
    uri = buffer.get("uri")
    if uri is None:
        if binary is None or index != 0:
            raise MeshCheckError(f"buffer {index} has no uri and there is no GLB BIN chunk")
        return len(binary)
    if not isinstance(uri, str):
        raise MeshCheckError(f"buffer {index}: uri {uri!r} is not a string")
    if uri.startswith("data:"):
        try:
            return len(base64.b64decode(uri.split(",", 1)[1], validate=True))
        except (IndexError, ValueError):
            raise MeshCheckError(f"buffer {index}: its data: URI is not base64")
    path = os.path.join(folder, unquote(uri))
    if not os.path.isfile(path):
        raise MeshCheckError(f"buffer {index}: its file {uri} is missing")
    return os.path.getsize(path)


def check_gltf(data, folder, binary=None):
    """The glTF JSON's buffers exist and hold byteLength bytes, and its buffer
    views and accessors lie inside them (VTK 9.1's reader reads past them).
    `folder` is where relative URIs point; `binary` a GLB's BIN chunk."""
    try:
        document = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as error:
        raise MeshCheckError(f"not glTF JSON ({error})")
    if not isinstance(document, dict) or not isinstance(document.get("asset"), dict):
        raise MeshCheckError("not glTF JSON: no 'asset' object")
    sizes = []
    for index, buffer in enumerate(_gltf_list(document, "buffers")):
        declared = _gltf_size(buffer, "byteLength", f"buffer {index}")
        actual = _gltf_buffer_size(index, buffer, folder, binary)
        if actual < declared:
            raise MeshCheckError(f"buffer {index} declares {declared} bytes but has {actual}: "
                                 "truncated")
        sizes.append(declared)
    views = []
    for index, view in enumerate(_gltf_list(document, "bufferViews")):
        what = f"buffer view {index}"
        buffer = view.get("buffer")
        if not isinstance(buffer, int) or not 0 <= buffer < len(sizes):
            raise MeshCheckError(f"{what}: buffer {buffer!r} does not exist")
        end = _gltf_size(view, "byteOffset", what) + _gltf_size(view, "byteLength", what)
        if end > sizes[buffer]:
            raise MeshCheckError(f"{what} ends at byte {end}, past its buffer's "
                                 f"{sizes[buffer]}")
        views.append(view)
    for index, accessor in enumerate(_gltf_list(document, "accessors")):
        _check_gltf_accessor(index, accessor, views)


def _check_gltf_accessor(index, accessor, views):
    what = f"accessor {index}"
    element = GLTF_COMPONENT_BYTES.get(accessor.get("componentType"), 0) * \
        GLTF_TYPE_COMPONENTS.get(accessor.get("type"), 0)
    if element == 0:
        raise MeshCheckError(f"{what}: unknown componentType or type")
    count = _gltf_size(accessor, "count", what)
    if "bufferView" not in accessor:
        return  # all zeros (or sparse), nothing is read from a buffer
    view = accessor["bufferView"]
    if not isinstance(view, int) or not 0 <= view < len(views):
        raise MeshCheckError(f"{what}: buffer view {view!r} does not exist")
    stride = _gltf_size(views[view], "byteStride", f"buffer view {view}") or element
    end = _gltf_size(accessor, "byteOffset", what) + (stride * (count - 1) + element
                                                      if count else 0)
    if end > _gltf_size(views[view], "byteLength", f"buffer view {view}"):
        raise MeshCheckError(f"{what}: {count} elements need {end} bytes of buffer view "
                             f"{view}, which has fewer")
