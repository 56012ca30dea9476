"""targets: reading template files and folders, refusing unusable templates."""

import cv2
import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin.errors import TemplateError
from gcp_detect.gcp_plugin.targets import MIN_TEMPLATE_PX, checkerboard, load_templates, read_template


def _write_image(path, img):
    ok, buf = cv2.imencode(path.suffix, img)
    assert ok
    buf.tofile(str(path))
    return str(path)


def test_template_file_is_read_as_grey_checkerboard(tmp_path):
    path = tmp_path / "target.png"
    synthetic.write_template(str(path), 40)
    (t,) = load_templates(str(path))
    assert t.name == "target" and t.image.shape == (40, 40) and t.image.dtype == np.float32
    np.testing.assert_allclose(t.image, checkerboard(40))


def test_colour_template_is_converted_from_bgr(tmp_path):
    # OpenCV decodes BGR: a pure blue square (B=255) must weigh 0.114, not 0.299.
    img = np.zeros((16, 16, 3), np.uint8)
    img[:8, :, 0] = 255
    (t,) = load_templates(_write_image(tmp_path / "blue.png", img))
    assert t.image[0, 0] == pytest.approx(0.114 * 255, abs=0.6)
    assert t.image[15, 0] == pytest.approx(0.0, abs=0.6)


def test_folder_of_templates_is_read_in_name_order(tmp_path):
    for name, size in (("b_large", 48), ("a_small", 32), ("c_mid", 40)):
        synthetic.write_template(str(tmp_path / f"{name}.png"), size)
    (tmp_path / "notes.txt").write_text("not a template")
    templates = load_templates(str(tmp_path))
    assert [t.name for t in templates] == ["a_small", "b_large", "c_mid"]
    assert [t.footprint for t in templates] == [32, 48, 40]


def test_files_and_folders_can_be_mixed(tmp_path):
    folder = tmp_path / "set"
    folder.mkdir()
    synthetic.write_template(str(folder / "one.png"), 32)
    synthetic.write_template(str(tmp_path / "two.tif"), 24)
    assert [t.name for t in load_templates([str(folder), str(tmp_path / "two.tif")])] == ["one", "two"]


def test_blank_template_is_refused(tmp_path):
    path = _write_image(tmp_path / "blank.png", np.full((40, 40), 128, np.uint8))
    with pytest.raises(TemplateError, match="blank") as err:
        load_templates(path)
    assert path in str(err.value)


def test_text_file_named_png_is_refused(tmp_path):
    path = tmp_path / "fake.png"
    path.write_text("this is not an image\n")
    with pytest.raises(TemplateError, match="not a readable image") as err:
        read_template(str(path))
    assert str(path) in str(err.value)


def test_empty_file_is_refused(tmp_path):
    path = tmp_path / "empty.png"
    path.write_bytes(b"")
    with pytest.raises(TemplateError, match="not a readable image"):
        read_template(str(path))


def test_too_small_template_is_refused(tmp_path):
    small = MIN_TEMPLATE_PX - 2
    path = _write_image(tmp_path / "tiny.png", checkerboard(small).astype(np.uint8))
    with pytest.raises(TemplateError, match=f"at least {MIN_TEMPLATE_PX} px") as err:
        load_templates(path)
    assert f"{small}x{small}" in str(err.value)


def test_missing_template_is_refused(tmp_path):
    with pytest.raises(TemplateError, match="not found"):
        load_templates(str(tmp_path / "nope.png"))


def test_folder_without_images_is_refused(tmp_path):
    (tmp_path / "readme.txt").write_text("x")
    with pytest.raises(TemplateError, match="holds no template"):
        load_templates(str(tmp_path))


def test_repeated_template_names_are_refused(tmp_path):
    synthetic.write_template(str(tmp_path / "t.png"), 32)
    synthetic.write_template(str(tmp_path / "t.tif"), 32)
    with pytest.raises(TemplateError, match="unique.*t"):
        load_templates(str(tmp_path))


def test_no_template_given_is_refused():
    with pytest.raises(TemplateError, match="no template"):
        load_templates([])


@pytest.mark.parametrize("kind", ["checkerboard", "cross", "ring"])
@pytest.mark.parametrize("size", [7, 48, 200, 512])
def test_render_target_in_bands_is_the_one_shot_rendering(kind, size):
    """Drawing in bands of rows changes nothing at template sizes (8x8 samples per pixel)."""
    from gcp_detect.gcp_plugin.targets import DARK_LEVEL, LIGHT_LEVEL, render_target, target_pattern

    ss = 8
    offs = (np.arange(size * ss) + 0.5) / (size * ss) - 0.5
    vv, uu = np.meshgrid(offs, offs, indexing="ij")
    refl = target_pattern(kind)(uu, vv).reshape(size, ss, size, ss).mean(axis=(1, 3))
    expected = (DARK_LEVEL + (LIGHT_LEVEL - DARK_LEVEL) * refl).astype(np.float32)
    assert np.array_equal(render_target(kind, size), expected)


def test_render_target_at_print_size():
    """600 mm at 300 DPI: 7087 px, drawn in bands (the one-shot 8x8 rendering needed tens of GB)."""
    from gcp_detect.gcp_plugin.targets import DARK_LEVEL, LIGHT_LEVEL, render_target

    img = render_target("cross", 7087)
    assert img.shape == (7087, 7087) and img.dtype == np.float32
    assert img.min() == pytest.approx(DARK_LEVEL) and img.max() == pytest.approx(LIGHT_LEVEL)
    assert img[3543, 3543] == pytest.approx(LIGHT_LEVEL) and img[10, 10] == pytest.approx(DARK_LEVEL)
