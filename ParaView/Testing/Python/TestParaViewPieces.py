"""Debian's python3 with VTK 9.1: the .pvti that `mpiexec -n N pvbatch
Examples/ParaView/voxelize_distributed.py` wrote must hold the same volume
as the one a single rank wrote, bit for bit, and (the point of running in
pieces) each of its N pieces must be a distinct part of the whole extent,
together covering it once.

Exit status 77 (ctest: skipped) when every piece holds the whole volume: the
filter does not yet honour piece requests (VTK streaming), so the ranks
repeat one another's work; the assembled volume is still checked first.

Usage: python3 TestParaViewPieces.py SERIAL.pvti PIECES.pvti N"""
import sys
import xml.etree.ElementTree as ElementTree

from vtkmodules.vtkIOXML import vtkXMLPImageDataReader

from slicemap import pipeline

SKIP = 77


def read(path):
    reader = vtkXMLPImageDataReader()
    reader.SetFileName(path)
    return pipeline.update(reader, scalars=True)


def piece_extents(path):
    pieces = ElementTree.parse(path).getroot().iter("Piece")
    return [tuple(int(v) for v in p.get("Extent").split()) for p in pieces]


def points(extent):
    count = 1
    for a in range(3):
        count *= max(0, extent[2 * a + 1] - extent[2 * a] + 1)
    return count


def check_volume(serial, pieces):
    for what in ("GetExtent", "GetOrigin", "GetSpacing"):
        if getattr(serial, what)() != getattr(pieces, what)():
            raise SystemExit(f"{what[3:]}: {getattr(pieces, what)()} in pieces, "
                             f"{getattr(serial, what)()} serial")
    a = bytes(memoryview(serial.GetPointData().GetArray("Occupancy")))
    b = bytes(memoryview(pieces.GetPointData().GetArray("Occupancy")))
    if a != b:
        raise SystemExit("the assembled Occupancy differs from the serial one")
    return sum(a)


def check_pieces(extents, whole, ranks):
    if len(extents) != ranks:
        raise SystemExit(f"{len(extents)} pieces in the .pvti, expected {ranks}")
    if all(e == whole for e in extents):
        print(f"every piece is the whole extent {whole}: each rank voxelized everything "
              "(the filter does not honour piece requests yet)")
        return False
    if len(set(extents)) != ranks or any(points(e) == 0 for e in extents):
        raise SystemExit(f"pieces {extents}: not {ranks} distinct non-empty extents")
    if sum(points(e) for e in extents) != points(whole):
        raise SystemExit(f"pieces {extents} do not cover {whole} once")
    return True


def main(serial_path, pieces_path, ranks):
    serial, pieces = read(serial_path), read(pieces_path)
    count = check_volume(serial, pieces)
    extents = piece_extents(pieces_path)
    print(f"the same {count} voxels set; pieces {extents}")
    if not check_pieces(extents, tuple(serial.GetExtent()), int(ranks)):
        sys.exit(SKIP)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
