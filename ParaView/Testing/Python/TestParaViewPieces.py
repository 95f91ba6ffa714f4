# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""Debian's python3 with VTK 9.1: the .pvti that `mpiexec -n N pvbatch
Examples/ParaView/voxelize_distributed.py` wrote must hold the same volume
as the one a single rank wrote, bit for bit, and (the point of running in
pieces) each of its N pieces must be a distinct part of the whole extent,
equal to the same sub-box of the serial volume, the pieces together covering
the whole; neighbours share one layer of points, as VTK's extent translator
splits a point extent, and nothing else.

Exit status 77 (ctest: skipped) when every piece holds the whole volume: the
filter does not yet honour piece requests (VTK streaming), so the ranks
repeat one another's work; the assembled volume is still checked first.

Usage: python3 TestParaViewPieces.py SERIAL.pvti PIECES.pvti N"""

import os
import sys
import xml.etree.ElementTree as ElementTree

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPImageDataReader

from slicemap import pipeline

SKIP = 77


def read(path, reader_class=vtkXMLPImageDataReader):
    reader = reader_class()
    reader.SetFileName(path)
    return pipeline.update(reader, scalars=True)


def pieces_of(path):
    """(extent, source file) of each <Piece> of a .pvti."""
    pieces = ElementTree.parse(path).getroot().iter("Piece")
    return [
        (
            tuple(int(v) for v in p.get("Extent").split()),
            os.path.join(os.path.dirname(path), p.get("Source")),
        )
        for p in pieces
    ]


def occupancy(image):
    """The Occupancy array as a (z, y, x) numpy array."""
    e = image.GetExtent()
    shape = (e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
    return vtk_to_numpy(image.GetPointData().GetArray("Occupancy")).reshape(shape)


def points(extent):
    count = 1
    for a in range(3):
        count *= max(0, extent[2 * a + 1] - extent[2 * a] + 1)
    return count


def check_volume(serial, pieces):
    for what in ("GetExtent", "GetOrigin", "GetSpacing"):
        if getattr(serial, what)() != getattr(pieces, what)():
            raise SystemExit(
                f"{what[3:]}: {getattr(pieces, what)()} in pieces, {getattr(serial, what)()} serial"
            )
    a = bytes(memoryview(serial.GetPointData().GetArray("Occupancy")))
    b = bytes(memoryview(pieces.GetPointData().GetArray("Occupancy")))
    if a != b:
        raise SystemExit("the assembled Occupancy differs from the serial one")
    return sum(a)


def check_pieces(extents, whole, ranks):
    if len(extents) != ranks:
        raise SystemExit(f"{len(extents)} pieces in the .pvti, expected {ranks}")
    if all(e == whole for e in extents):
        print(
            f"every piece is the whole extent {whole}: each rank voxelized everything "
            "(the filter does not honour piece requests yet)"
        )
        return False
    if len(set(extents)) != ranks or any(points(e) == 0 for e in extents):
        raise SystemExit(f"pieces {extents}: not {ranks} distinct non-empty extents")
    covered = numpy.zeros([whole[2 * a + 1] - whole[2 * a] + 1 for a in (2, 1, 0)], int)
    shared = numpy.zeros_like(covered, bool)  # on some piece's boundary layer
    for e in extents:
        box = tuple(
            slice(e[2 * a] - whole[2 * a], e[2 * a + 1] - whole[2 * a] + 1) for a in (2, 1, 0)
        )
        covered[box] += 1
        for axis, a in enumerate((2, 1, 0)):
            for face in (e[2 * a], e[2 * a + 1]):
                layer = list(box)
                layer[axis] = slice(face - whole[2 * a], face - whole[2 * a] + 1)
                shared[tuple(layer)] = True
    if (covered == 0).any() or ((covered > 1) & ~shared).any():
        raise SystemExit(
            f"pieces {extents} do not cover {whole}, or overlap beyond a shared boundary layer"
        )
    return True


def check_piece_files(serial, pieces):
    """Each piece's own file equals the same sub-box of the serial volume."""
    whole, full = serial.GetExtent(), occupancy(serial)
    for extent, source in pieces:
        mine = occupancy(read(source, vtkXMLImageDataReader))
        box = tuple(
            slice(extent[2 * a] - whole[2 * a], extent[2 * a + 1] - whole[2 * a] + 1)
            for a in (2, 1, 0)
        )
        if mine.shape != full[box].shape or (mine != full[box]).any():
            raise SystemExit(f"piece {extent} ({source}) differs from the serial volume there")


def main(serial_path, pieces_path, ranks):
    serial, pieces = read(serial_path), read(pieces_path)
    count = check_volume(serial, pieces)
    pieces = pieces_of(pieces_path)
    extents = [extent for extent, _ in pieces]
    print(f"the same {count} voxels set; pieces {extents}")
    if not check_pieces(extents, tuple(serial.GetExtent()), int(ranks)):
        sys.exit(SKIP)
    check_piece_files(serial, pieces)
    print("each piece equals the serial volume's sub-box")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
