# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Structural checks of mesh files before VTK's readers see them.

VTK 9.1's PLY reader frees invalid pointers (the process aborts) on a
truncated file, its STL reader silently returns part of a truncated binary
file, its OBJ reader reads 'nan' and 'inf' coordinates as other numbers, and
its glTF reader crashes (SIGSEGV) on a buffer file that is missing or shorter
than the JSON says, and reads a short data: URI as zeros, and its XML readers
abort (std::bad_alloc) on a piece that declares absurd counts. These checks
walk the file's declared structure and raise MeshCheckError naming what is
wrong, so the readers only ever get files whose sizes and counts are
consistent. They read the file once (an STL file: its header only) and keep no
copy of it beyond that.
"""

import base64
import json
import os
import re
import struct
from urllib.parse import unquote

import numpy

PLY_TYPES = {
    "char": "b",
    "int8": "b",
    "uchar": "B",
    "uint8": "B",
    "short": "h",
    "int16": "h",
    "ushort": "H",
    "uint16": "H",
    "int": "i",
    "int32": "i",
    "uint": "I",
    "uint32": "I",
    "float": "f",
    "float32": "f",
    "double": "d",
    "float64": "d",
}


# the face lists VTK's PLY reader takes as vertex indices
INDEX_LISTS = ("vertex_indices", "vertex_index")


class MeshCheckError(ValueError):
    """The file's structure is inconsistent (truncated, garbage, bad counts)."""


def check_file(path, ext):
    """Check `path` (a mesh file of extension `ext`) where its format is fragile."""
    if ext == ".ply":
        with open(path, "rb") as f:
            check_ply(f.read())
    elif ext == ".stl":
        with open(path, "rb") as f:
            check_stl(f)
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
_BAD_VERTEX = re.compile(
    rb"^v[ \t](?![ \t]*%s[ \t]+%s[ \t]+%s(?:[ \t\r]|$))" % ((_NUMBER,) * 3), re.MULTILINE
)


def check_obj(data):
    """Every vertex ('v x y z') must start with three numbers; VTK's reader turns
    words it cannot parse (nan, inf) into other values without a word."""
    bad = _BAD_VERTEX.search(data)
    if bad:
        number = data.count(b"\n", 0, bad.start()) + 1
        end = data.find(b"\n", bad.start())
        text = data[bad.start() : end if end >= 0 else len(data)].decode("latin-1").strip()[:60]
        raise MeshCheckError(
            f"line {number}: '{text}' is not a vertex of three finite "
            "numbers (NaN or infinite coordinates are refused)"
        )


def _stl_head(f):
    """The first 84 bytes of `f`, and its first 512 bytes after leading whitespace."""
    start = f.read(84)
    head = start.lstrip()
    while len(head) < 512:
        more = f.read(4096)
        if not more:
            break
        head = head + more if head else more.lstrip()
    return start, head[:512]


def check_stl(f):
    """A binary STL must hold the 50 bytes of each triangle its header declares.

    Reads only the header of the open file `f`, not the triangles: the check
    costs the same for any size of file."""
    size = os.fstat(f.fileno()).st_size
    start, head = _stl_head(f)
    looks_ascii = head[:5].lower() == b"solid" and all(
        32 <= c < 127 or c in (9, 10, 13) for c in head
    )
    if size >= 84:
        (count,) = struct.unpack_from("<I", start, 80)
        expected = 84 + 50 * count
        if size >= expected and not (looks_ascii and b"facet" in head):
            return
        if not looks_ascii:
            raise MeshCheckError(
                f"binary STL declares {count} triangles ({expected} bytes) but the file has "
                f"{size} bytes: truncated or not an STL file"
            )
    if not looks_ascii:
        raise MeshCheckError(
            f"not an STL file: {size} bytes, neither ASCII ('solid ...') nor a binary "
            "STL (84-byte header and 50 bytes a triangle)"
        )


# VTK's PLY reader reads lines of at most this many bytes (fgets into 4096)
PLY_LINE_MAX = 4093


def _vtk_words(line):
    """The words VTK 9.1's PLY reader sees in one line (vtkPLY::get_words): the
    line ends at a NUL byte, 'vertex_index' becomes 'vertex_indices' (and ends
    the line), tabs and carriage returns are spaces, and only spaces part words."""
    line = line.split(b"\0", 1)[0]
    at = line.find(b"vertex_index")
    if at >= 0:
        line = line[:at] + b"vertex_indices"
    words = line.replace(b"\t", b" ").replace(b"\r", b" ").split(b" ")
    return [w.decode("latin-1") for w in words if w]


def _ply_lines(data, start, number):
    """(number, start, end) of each line from `start` (line `number`), as VTK
    reads them: at '\n' only; refused when longer than VTK's reader takes."""
    while start < len(data):
        end = data.find(b"\n", start)
        end = len(data) if end < 0 else end
        if end - start > PLY_LINE_MAX:
            raise MeshCheckError(
                f"PLY line {number} is longer than VTK's reader takes ({PLY_LINE_MAX} bytes)"
            )
        yield number, start, end
        start = end + 1
        number += 1


def _parse_ply_header(data):
    """The header as VTK's reader parses it, line by line up to 'end_header'."""
    lines = _ply_lines(data, 0, 1)
    first = next(lines, None)
    if first is None or _vtk_words(data[first[1] : first[2]])[:1] != ["ply"]:
        raise MeshCheckError("not a PLY file: it must start with 'ply' and have 'end_header'")
    fmt = None
    body = None
    elements = []  # (name, count, [(kind, type, count type)])
    indices = []  # (element, property) of the faces' vertex index lists
    scalars = set()  # (element, name) of the scalar properties
    for number, start, end in lines:
        words = _vtk_words(data[start:end])
        raw = " ".join(words)
        if not words:
            raise MeshCheckError(f"PLY header line {number} is blank")
        if words[0] == "end_header":
            body = (end + 1, number + 1)
            break
        if words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "format":
            if len(words) < 2 or words[1] not in (
                "ascii",
                "binary_little_endian",
                "binary_big_endian",
            ):
                raise MeshCheckError(f"PLY header line {number}: unknown format '{raw}'")
            fmt = words[1]
        elif words[0] == "element":
            if len(words) != 3 or not (words[2].isascii() and words[2].isdigit()):
                raise MeshCheckError(f"PLY header line {number}: bad element '{raw}'")
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property":
            _add_ply_property(words, number, elements, indices)
            if len(words) == 3:
                scalars.add((len(elements) - 1, words[2]))
        else:
            raise MeshCheckError(f"PLY header line {number}: unknown keyword '{words[0]}'")
    if body is None:
        raise MeshCheckError("not a PLY file: it must start with 'ply' and have 'end_header'")
    _check_ply_elements(elements, indices, scalars)
    if fmt is None:
        raise MeshCheckError("PLY header has no 'format' line")
    return fmt, elements, body, indices


def _check_ply_elements(elements, indices, scalars):
    """What VTK's reader needs of the elements it reads (it crashes otherwise,
    on its way out of "Cannot read geometry" too): one 'vertex' element with
    x, y and z, one 'face' element at most, with a vertex index list."""
    names = [name for name, _, _ in elements]
    for name in ("vertex", "face"):
        if names.count(name) > 1:
            raise MeshCheckError(f"PLY header declares the element '{name}' twice")
    if "vertex" not in names:
        raise MeshCheckError("PLY header declares no 'vertex' element")
    for axis in "xyz":
        if (names.index("vertex"), axis) not in scalars:
            raise MeshCheckError(f"PLY element 'vertex' has no scalar property '{axis}'")
    if "face" in names and not any(elements[e][0] == "face" for e, _ in indices):
        raise MeshCheckError("PLY element 'face' has no 'vertex_indices' list property")


def _add_ply_property(words, number, elements, indices):
    raw = " ".join(words)
    if not elements:
        raise MeshCheckError(f"PLY header line {number}: property before any element")
    if len(words) == 5 and words[1] == "list" and words[2] in PLY_TYPES and words[3] in PLY_TYPES:
        if elements[-1][0] == "face" and words[4] in INDEX_LISTS:
            indices.append((len(elements) - 1, len(elements[-1][2])))
        elements[-1][2].append(("list", PLY_TYPES[words[3]], PLY_TYPES[words[2]]))
    elif len(words) == 3 and words[1] in PLY_TYPES:
        if elements[-1][0] == "face" and words[2] in INDEX_LISTS:
            raise MeshCheckError(f"PLY header line {number}: '{words[2]}' must be a list")
        elements[-1][2].append(("scalar", PLY_TYPES[words[1]], None))
    else:
        raise MeshCheckError(f"PLY header line {number}: bad property '{raw}'")


def check_ply(data):
    """Every element the PLY header declares must be present in full, and every
    face's vertex indices must name one of its vertices (VTK's reader takes any
    index and crashes on some)."""
    fmt, elements, (pos, line), indices = _parse_ply_header(data)
    vertices = sum(count for name, count, _ in elements if name == "vertex")
    if fmt == "ascii":
        _check_ply_ascii(_ply_lines(data, pos, line), data, elements, indices, vertices)
        return
    pos = min(pos, len(data))
    order = "<" if fmt == "binary_little_endian" else ">"
    for number, (name, count, props) in enumerate(elements):
        wanted = [prop for element, prop in indices if element == number]
        if all(kind == "scalar" for kind, _, _ in props):
            size = struct.calcsize(order + "".join(t for _, t, _ in props)) * count
            if pos + size > len(data):
                raise MeshCheckError(
                    f"PLY element '{name}' needs {size} bytes for {count} items but only "
                    f"{len(data) - pos} remain: the file is truncated"
                )
            pos += size
            continue
        pos = _walk_binary_lists(data, pos, order, (name, count, props), wanted, vertices)


def _check_indices(values, name, vertices):
    """values: one item's (or every item's) vertex indices, a numpy array (of
    floats too, NaN included, where the header says so)."""
    bad = values[~((values >= 0) & (values < vertices))]
    if bad.size:
        value = bad[0].item()
        if isinstance(value, float) and value.is_integer():
            value = int(value)
        raise MeshCheckError(
            f"PLY element '{name}' refers to vertex {value} but the file "
            f"declares {vertices} vertices"
        )


def _walk_binary_lists(data, pos, order, element, wanted, vertices):
    """Past a binary element with lists; wanted: its properties that are vertex
    index lists, checked against the number of vertices."""
    name, count, props = element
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
        raise MeshCheckError(f"PLY element '{name}' is truncated after its first item") from None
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
            view = (
                numpy.frombuffer(
                    data, dtype=numpy.dtype(order + ctype), count=count, offset=start + offset
                )
                if stride == struct.calcsize(ctype)
                else numpy.ndarray(
                    (count,), numpy.dtype(order + ctype), data, start + offset, (stride,)
                )
            )
            if not numpy.all(view == n):
                uniform = False
                break
            offset += struct.calcsize(ctype) + n * struct.calcsize(item)
        if uniform:
            _check_uniform_indices(data, start, order, element, sizes, stride, wanted, vertices)
            return start + stride * count
    return _walk_items(data, start, order, element, wanted, vertices)


def _check_uniform_indices(data, start, order, element, sizes, stride, wanted, vertices):
    """The index lists of an element whose items all have the first one's
    sizes, through one strided view each."""
    name, count, _ = element
    offset = 0
    for number, size in enumerate(sizes):
        if isinstance(size, int):
            offset += size
            continue
        ctype, n, item = size
        if number in wanted and n > 0:
            itemsize = struct.calcsize(item)
            _check_indices(
                numpy.ndarray(
                    (count, n),
                    numpy.dtype(order + item),
                    data,
                    start + offset + struct.calcsize(ctype),
                    (stride, itemsize),
                ),
                name,
                vertices,
            )
        offset += struct.calcsize(ctype) + n * struct.calcsize(item)


def _walk_items(data, pos, order, element, wanted, vertices):
    """Past a binary element item by item (lists of varying lengths)."""
    name, count, props = element
    for index in range(count):
        for number, (kind, item, ctype) in enumerate(props):
            if kind == "scalar":
                pos += struct.calcsize(item)
            elif pos + struct.calcsize(ctype) > len(data):
                pos = len(data) + 1
            else:
                (n,) = struct.unpack_from(order + ctype, data, pos)
                if n < 0:
                    raise MeshCheckError(
                        f"PLY element '{name}' item {index} has a negative list length {n}"
                    )
                first = pos + struct.calcsize(ctype)
                pos = first + n * struct.calcsize(item)
                if number in wanted and pos <= len(data):
                    _check_indices(
                        numpy.frombuffer(data, numpy.dtype(order + item), n, first), name, vertices
                    )
            if pos > len(data):
                raise MeshCheckError(
                    f"PLY element '{name}' ends at item {index} of {count}: the file is truncated"
                )
    return pos


def _check_ply_ascii(lines, data, elements, indices, vertices):
    """Enough lines, each with as many values as the header's properties need
    (VTK's ASCII reader reads past the end of short lines and files, and takes
    a blank line for an item), and vertex indices that name vertices."""
    for number, (name, count, props) in enumerate(elements):
        wanted = [prop for element, prop in indices if element == number]
        for index in range(count):
            line = next(lines, None)
            if line is None:
                raise MeshCheckError(
                    f"PLY element '{name}' ends at item {index} of {count}: the file is truncated"
                )
            _check_ascii_item(data[line[1] : line[2]], index, (name, props), wanted, vertices)


def _check_ascii_item(line, index, element, wanted, vertices):
    name, props = element
    words = _vtk_words(line)
    need = 0
    listed = []  # the item's vertex indices
    try:
        for prop, (kind, _, _) in enumerate(props):
            if kind == "scalar":
                need += 1
                continue
            n = int(words[need])
            if n < 0 or len(words) < need + 1 + n:
                raise ValueError
            if prop in wanted:
                listed += [float(w) for w in words[need + 1 : need + 1 + n]]
            need += 1 + n
    except (IndexError, ValueError):
        need = -1
    if need < 0 or len(words) < need:
        raise MeshCheckError(
            f"PLY element '{name}' item {index}: '{' '.join(words)[:60]}' "
            "does not match the header's properties"
        )
    _check_indices(numpy.array(listed), name, vertices)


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
    head = data[: data.find(b"<AppendedData")] if b"<AppendedData" in data else data
    for attributes in _PIECE.findall(head):
        for what, count in _COUNT.findall(attributes):
            values = int(count) * (3 if what == b"Points" else 1)
            if values > len(data) * DEFLATE_MOST:
                raise MeshCheckError(
                    f"a piece declares {int(count)} {what.decode().lower()}, more than the "
                    f"file's {len(data)} bytes can possibly hold (even compressed)"
                )
    for name in _PIECE_FILE.findall(head):
        piece = os.path.join(os.path.dirname(path), name.decode("utf-8", "replace"))
        if piece.lower().endswith((".vtp", ".vtu")) and os.path.isfile(piece):
            try:
                check_vtk_xml(piece)
            except MeshCheckError as error:
                raise MeshCheckError(
                    f"its piece {name.decode('utf-8', 'replace')}: {error}"
                ) from error


GLTF_COMPONENT_BYTES = {5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4}
GLTF_TYPE_COMPONENTS = {
    "SCALAR": 1,
    "VEC2": 2,
    "VEC3": 3,
    "VEC4": 4,
    "MAT2": 4,
    "MAT3": 9,
    "MAT4": 16,
}


def check_glb(data, folder):
    """A binary glTF: the 12-byte header's length is the file's, its JSON chunk
    is whole, and the JSON's buffers fit the BIN chunk or their files."""
    if len(data) < 20 or data[:4] != b"glTF":
        raise MeshCheckError("not a binary glTF file: it must start with 'glTF'")
    version, length = struct.unpack_from("<II", data, 4)
    if version != 2:
        raise MeshCheckError(f"binary glTF version {version}; only version 2 is read")
    if length != len(data):
        raise MeshCheckError(
            f"the header says {length} bytes but the file has {len(data)}: "
            "truncated or not a glTF file"
        )
    json_length, kind = struct.unpack_from("<I4s", data, 12)
    if kind != b"JSON" or 20 + json_length > len(data):
        raise MeshCheckError("the first chunk is not a whole JSON chunk")
    binary, position = None, 20 + json_length
    if position + 8 <= len(data):
        bin_length, kind = struct.unpack_from("<I4s", data, position)
        if kind == b"BIN\0":
            binary = data[position + 8 : position + 8 + bin_length]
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
            raise MeshCheckError(f"buffer {index}: its data: URI is not base64") from None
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
        raise MeshCheckError(f"not glTF JSON ({error})") from error
    if not isinstance(document, dict) or not isinstance(document.get("asset"), dict):
        raise MeshCheckError("not glTF JSON: no 'asset' object")
    sizes = []
    for index, buffer in enumerate(_gltf_list(document, "buffers")):
        declared = _gltf_size(buffer, "byteLength", f"buffer {index}")
        actual = _gltf_buffer_size(index, buffer, folder, binary)
        if actual < declared:
            raise MeshCheckError(
                f"buffer {index} declares {declared} bytes but has {actual}: truncated"
            )
        sizes.append(declared)
    views = []
    for index, view in enumerate(_gltf_list(document, "bufferViews")):
        what = f"buffer view {index}"
        buffer = view.get("buffer")
        if not isinstance(buffer, int) or not 0 <= buffer < len(sizes):
            raise MeshCheckError(f"{what}: buffer {buffer!r} does not exist")
        end = _gltf_size(view, "byteOffset", what) + _gltf_size(view, "byteLength", what)
        if end > sizes[buffer]:
            raise MeshCheckError(f"{what} ends at byte {end}, past its buffer's {sizes[buffer]}")
        views.append(view)
    for index, accessor in enumerate(_gltf_list(document, "accessors")):
        _check_gltf_accessor(index, accessor, views)


def _check_gltf_accessor(index, accessor, views):
    what = f"accessor {index}"
    element = GLTF_COMPONENT_BYTES.get(accessor.get("componentType"), 0) * GLTF_TYPE_COMPONENTS.get(
        accessor.get("type"), 0
    )
    if element == 0:
        raise MeshCheckError(f"{what}: unknown componentType or type")
    count = _gltf_size(accessor, "count", what)
    if "bufferView" not in accessor:
        return  # all zeros (or sparse), nothing is read from a buffer
    view = accessor["bufferView"]
    if not isinstance(view, int) or not 0 <= view < len(views):
        raise MeshCheckError(f"{what}: buffer view {view!r} does not exist")
    stride = _gltf_size(views[view], "byteStride", f"buffer view {view}") or element
    end = _gltf_size(accessor, "byteOffset", what) + (
        stride * (count - 1) + element if count else 0
    )
    if end > _gltf_size(views[view], "byteLength", f"buffer view {view}"):
        raise MeshCheckError(
            f"{what}: {count} elements need {end} bytes of buffer view {view}, which has fewer"
        )
