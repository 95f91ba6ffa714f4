# SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers
# SPDX-License-Identifier: BSD-3-Clause
"""The voxelizations both flavours run on the same mesh, for
TestParaViewVoxelize.py (pvpython, the plugin's proxies) and
TestParaViewMatchesVTK.py (Debian's python3, the VTK 9.1 build): the
filter's properties by their ParaView names, enumerations by their entries.
Backend Auto (the filter's default) where a case names none; "defaults" sets
nothing, so both flavours run the filter's own defaults (Mode Auto, 256 voxels
along the longest side, FillRule NonZero). A case in SPHERES voxelizes that
sphere source (vtkSphereSource, ParaView's Sphere) instead of the mesh;
RESOLVED_FILL_RULE is what Mode Auto must choose in the cases without
options (1 NonZero: the closed mesh; 2 Winding: the open sphere)."""

CASES = {
    "defaults": {},
    "open-sphere-defaults": {},
    "surface-y": {"Dimensions": [40, 48, 44], "Mode": "Surface", "SlicingAxis": "Y"},
    "solid": {"Dimensions": [48, 48, 48], "Mode": "Solid", "FillRule": "Parity"},
    "solid-nonzero-fused": {
        "Backend": "GPU",
        "Dimensions": [32, 36, 40],
        "Mode": "Solid",
        "FillRule": "NonZero",
        "FuseAxes": 1,
    },
    "conservative-padded": {
        "Dimensions": [24, 24, 24],
        "Mode": "Conservative",
        "BoundsPadding": 2.5,
    },
    "solid-adaptive-x": {
        "Backend": "GPU",
        "Dimensions": [32, 32, 24],
        "Mode": "Solid",
        "FillRule": "Parity",
        "GridType": "Adaptive",
        "SlicingAxis": "X",
    },
    "solid-fraction-distance": {
        "Dimensions": [40, 40, 36],
        "Mode": "Solid",
        "VolumeFraction": 1,
        "SignedDistance": 1,
        "DistanceBand": 2.0,
    },
    "exact-solid-bounds": {
        "Backend": "Exact",
        "Dimensions": [24, 28, 32],
        "Mode": "Solid",
        "FillRule": "Parity",
        "ModelBounds": [-0.4, 0.3, -0.3, 0.45, -0.3, 0.35],
    },
}

# A sphere with two polar holes, with no options: Mode Auto's winding solid.
SPHERES = {
    "open-sphere-defaults": {
        "Radius": 1.0,
        "ThetaResolution": 32,
        "PhiResolution": 16,
        "StartPhi": 25.0,
        "EndPhi": 155.0,
    },
}
RESOLVED_FILL_RULE = {"defaults": 1, "open-sphere-defaults": 2}
