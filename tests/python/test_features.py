"""hnav.features: descriptors on numpy images — shapes, determinism, shift tolerance, depth needs, errors."""

import numpy as np
import pytest

import hnav


@pytest.fixture(scope="module")
def frame():
    return hnav.features.synthetic_frame(320, 240, seed=2)


def hamming(a, b):
    return np.unpackbits(np.bitwise_xor(a, b), axis=1).sum(axis=1)


def test_ours_describes_detected_keypoints(frame):
    rgb, depth, camera = frame
    assert rgb.shape == (240, 320, 3) and rgb.dtype == np.uint8 and depth.dtype == np.float32
    features = hnav.features.describe(rgb, depth, camera, features=300)
    k = len(features.indices)
    assert k > 50 and features.descriptors.shape == (k, 32) and features.descriptors.dtype == np.uint8
    assert features.keypoints.shape == (k, 2) and features.norm == "hamming"
    assert np.all(np.diff(features.indices) > 0) and features.indices.max() < 300
    again = hnav.features.describe(rgb, depth, camera, features=300)
    assert np.array_equal(again.descriptors, features.descriptors)
    assert features.to_dict() == {"descriptor": "ours", "count": k, "norm": "hamming", "bytes_per_row": 32}


def test_given_keypoints_and_a_shifted_frame(frame):
    rgb, depth, camera = frame
    detected = hnav.features.describe(rgb, depth, camera, features=200)
    inner = detected.keypoints[(detected.keypoints[:, 0] > 60) & (detected.keypoints[:, 0] < 240) &
                               (detected.keypoints[:, 1] > 60) & (detected.keypoints[:, 1] < 170)]
    same = hnav.features.describe(rgb, depth, camera, keypoints=inner)
    assert len(same.indices) > 10
    # The same scene shifted by 12 px right and 7 px down: the descriptors at the shifted points stay close,
    # far closer than those of unrelated keypoints.
    dx, dy = 12, 7
    rgb2, depth2 = np.zeros_like(rgb), np.zeros_like(depth)
    rgb2[dy:, dx:] = rgb[:-dy, :-dx]
    depth2[dy:, dx:] = depth[:-dy, :-dx]
    shifted = hnav.features.describe(rgb2, depth2, camera, keypoints=inner + (dx, dy))
    common = np.intersect1d(same.indices, shifted.indices)
    a = same.descriptors[np.searchsorted(same.indices, common)]
    b = shifted.descriptors[np.searchsorted(shifted.indices, common)]
    assert len(common) > 10
    matched = hamming(a, b).mean()
    unrelated = hamming(a, np.roll(b, 1, axis=0)).mean()
    assert matched < 0.4 * unrelated


def test_depth_is_needed_by_ours_but_not_by_orb(frame):
    rgb, depth, camera = frame
    raw = (depth * camera.depth_scale).astype(np.uint16)  # the camera's units also work
    assert len(hnav.features.describe(rgb, raw, camera).indices) > 0
    flat = np.zeros_like(depth)
    assert len(hnav.features.describe(rgb, flat, camera).indices) == 0
    orb = hnav.features.describe(rgb, flat, camera, descriptor="orb")
    assert len(orb.indices) > 0 and orb.descriptors.shape[1] == 32
    sift = hnav.features.describe(rgb, depth, camera, descriptor="sift", features=100)
    assert sift.descriptors.dtype == np.float32 and sift.descriptors.shape[1] == 128 and sift.norm == "l2"


def test_real_frame_from_files(data_file):
    directory = data_file("rgbd/tum-fr2-desk")
    rgb, depth, camera = hnav.features.load_frame(directory / "1.png", directory / "1_depth.png",
                                                  directory / "camera.yaml")
    assert rgb.shape[:2] == depth.shape and camera.fx > 0
    assert 0.2 < np.median(depth[depth > 0]) < 10  # metres
    assert len(hnav.features.describe(rgb, depth, directory / "camera.yaml").indices) > 100


def test_bad_images_raise_input_error(frame):
    rgb, depth, camera = frame
    with pytest.raises(hnav.InputError):
        hnav.features.describe(rgb[:, :, 0], depth, camera)
    with pytest.raises(hnav.InputError):
        hnav.features.describe(rgb, depth[:100], camera)
    bad = depth.copy()
    bad[3, 4] = np.nan
    with pytest.raises(hnav.InputError) as nan:
        hnav.features.describe(rgb, bad, camera)
    assert "(4, 3)" in str(nan.value)
    with pytest.raises(hnav.InputError):
        hnav.features.describe(rgb, depth, camera, descriptor="surf")
    with pytest.raises(hnav.InputError):
        hnav.features.describe(rgb, depth, hnav.features.Camera(fx=0, fy=1, cx=1, cy=1, depth_scale=1))
