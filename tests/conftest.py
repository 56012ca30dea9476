"""Test set-up shared by every test: the plugin is imported as the package ``gcp_detect``.

The repository root is the plugin folder. Putting it on sys.path would let its ``processing``
folder hide QGIS's own ``processing`` package, so the tests reach it through
``build/pkgroot/gcp_detect``, a link to the root, and the root itself is kept off sys.path.
The link is relative (``../..``), so it holds wherever the work tree is mounted (``make
test-qgis340`` bind-mounts it at another path inside a chroot); a link that points elsewhere, such
as an absolute one made in another location, is replaced.
"""

import dataclasses
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PKGROOT = os.path.join(ROOT, "build", "pkgroot")


def _prepare_path() -> None:
    link = os.path.join(PKGROOT, "gcp_detect")
    os.makedirs(PKGROOT, exist_ok=True)
    if os.path.realpath(link) != os.path.realpath(ROOT):
        tmp = f"{link}.{os.getpid()}.tmp"
        os.symlink(os.path.relpath(ROOT, PKGROOT), tmp)
        os.replace(tmp, link)  # atomic, also over a dangling or wrong link
    for entry in list(sys.path):
        if entry in ("", ".") or os.path.realpath(entry or ".") == ROOT:
            sys.path.remove(entry)
    if PKGROOT not in sys.path:
        sys.path.insert(0, PKGROOT)


_prepare_path()


def _dataclass_defaults(cls) -> dict:
    """A dataclass's field defaults as the class declares them (``default`` or ``default_factory``)."""
    out = {}
    for f in dataclasses.fields(cls):
        if f.default is not dataclasses.MISSING:
            out[f.name] = f.default
        elif f.default_factory is not dataclasses.MISSING:
            out[f.name] = f.default_factory()
    return out


@pytest.fixture
def dataclass_defaults():
    """``dataclass_defaults(DetectParams)``: the engine's defaults, read from the dataclass itself, to hold the CLI's
    and Processing's defaults against (issue 15: one source for every default)."""
    return _dataclass_defaults


_providers = []  # the registry deletes a provider it removes; Python must keep the others alive


@pytest.fixture
def gcp_provider(qgis_processing):
    """QGIS Processing initialised, with the GCP Detect provider registered (again, if a test removed it)."""
    from gcp_detect.processing.provider import GcpProvider
    from qgis.core import QgsApplication

    registry = QgsApplication.processingRegistry()
    provider = registry.providerById("gcp")
    if provider is None:
        provider = GcpProvider()
        assert registry.addProvider(provider)
        _providers.append(provider)
    return provider


@pytest.fixture(autouse=True, scope="session")
def _release_qgis_objects_before_exit(qgis_app):
    """Drop what still holds QGIS objects, while QGIS is alive: pytest-qgis calls exitQgis() when
    its session fixture ends, and a layer or context kept alive by the last failure's traceback
    (``sys.last_exc`` and friends) then crashes Python when it is collected after that (seen on
    QGIS 3.40: a segfault that swallowed the summary line of a failing run)."""
    yield
    import gc

    for name in ("last_exc", "last_type", "last_value", "last_traceback"):
        if hasattr(sys, name):
            setattr(sys, name, None)
    gc.collect()


# --- Robustness suites (issue 7): bad and awkward inputs, shared by the engine, CLI and Processing tests


class BadInputs:
    """The inputs of the robustness suites, each made once per session on first use: ``get(case)``.

    ``good`` is a 384 px EPSG:32633 orthophoto (2 cm) with four 44 px checkerboards, three of
    them turned (``truth``: their centres); every raster case is that scene in another form.
    Searched with 256 px tiles and 128 px overlap it spans 2 x 2 tiles.
    """

    SIZE = 384
    TARGET_PX = 44
    BIG_PX = 80  # the target of the template-larger-than-a-tile case
    CUT_BOX = (60, 60, 80, 140)  # col0, row0, col1, row1: masks the left 5.6 px of the first target
    ORIGIN = (500000.0, 5000000.0)
    # (a, b, c, d, e, f): x = a*col + b*row + c, y = d*col + e*row + f; b != d so a swap shows
    AFFINES = {
        "rotated": (0.02 * 0.8660254037844387, 0.02 * 0.5, 500000.0, 0.02 * 0.5, -0.02 * 0.8660254037844387, 5000000.0),
        "sheared": (0.02, 0.006, 500000.0, -0.004, -0.021, 5000000.0),
    }
    CASES = ("good", "template", "missing", "zero_bytes", "truncated", "text_tif", "jpeg", "no_crs", "identity",
             "rotated", "sheared", "uint16", "float_nan", "one_band", "rgba", "palette", "all_nodata", "tiny",
             "big", "big_template", "blank_template", "broken_template")

    def __init__(self, folder):
        from gcp_detect.gcp_plugin.synthetic import Shape

        self.folder = str(folder)
        px = self.TARGET_PX
        self.targets = (
            Shape("checker", 96.4, 100.2, px), Shape("checker", 282.7, 96.5, px, 25.0),
            Shape("checker", 100.3, 284.6, px, -40.0), Shape("checker", 280.5, 280.8, px, 60.0),
        )
        self.big_targets = (Shape("checker", 110.3, 120.6, self.BIG_PX), Shape("checker", 270.5, 260.2, self.BIG_PX, 30.0))
        self._made = {}

    @property
    def truth(self):
        import numpy as np

        return np.array([(s.x, s.y) for s in self.targets])

    def path(self, name: str) -> str:
        return os.path.join(self.folder, name)

    def get(self, case: str) -> str:
        if case not in self._made:
            self._made[case] = getattr(self, "_" + case)()
        return self._made[case]

    def copy_as(self, name: str, case: str = "good", folder: str = "") -> str:
        """The raster of ``case`` under another file name (in a sub-folder ``folder``)."""
        import shutil

        os.makedirs(self.path(folder), exist_ok=True)
        path = os.path.join(self.path(folder), name)
        if not os.path.exists(path):
            shutil.copyfile(self.get(case), path)
        return path

    def _render(self, name, width=None, height=None, shapes=None, **kwargs):
        from gcp_detect.gcp_plugin import synthetic

        path = self.path(name)
        synthetic.render_orthophoto(path, width or self.SIZE, height or self.SIZE,
                                    self.targets if shapes is None else shapes, seed=5, **kwargs)
        return path

    def _grey(self):
        import numpy as np
        from gcp_detect.gcp_plugin import synthetic

        return np.clip(np.round(synthetic.render_array(self.SIZE, self.SIZE, self.targets, seed=5)), 0, 255).astype("uint8")

    def _write(self, name, data, **profile):
        import rasterio
        from rasterio.transform import Affine

        profile.setdefault("crs", "EPSG:32633")
        profile.setdefault("transform", Affine(0.02, 0, self.ORIGIN[0], 0, -0.02, self.ORIGIN[1]))
        path = self.path(name)
        with rasterio.open(path, "w", driver="GTiff", width=data.shape[-1], height=data.shape[-2],
                           count=1, dtype=str(data.dtype), **profile) as dst:
            dst.write(data, 1)
        return path

    def _set_transform(self, path, affine):
        import warnings

        import rasterio
        from rasterio.errors import NotGeoreferencedWarning
        from rasterio.transform import Affine

        with warnings.catch_warnings():  # the identity case is wanted here
            warnings.simplefilter("ignore", NotGeoreferencedWarning)
            with rasterio.open(path, "r+") as dst:
                dst.transform = Affine(*affine)
        return path

    def _good(self):
        return self._render("good.tif")

    def _template(self):
        from gcp_detect.gcp_plugin import synthetic

        path = self.path("template.png")
        synthetic.write_template(path, self.TARGET_PX)
        return path

    def _missing(self):
        return self.path("missing.tif")

    def _zero_bytes(self):
        path = self.path("zero_bytes.tif")
        open(path, "wb").close()
        return path

    def _truncated(self):
        """The good GeoTIFF cut in half: its header and first tile are whole, the rest is gone."""
        with open(self.get("good"), "rb") as fh:
            data = fh.read()
        path = self.path("truncated.tif")
        with open(path, "wb") as fh:
            fh.write(data[: len(data) // 2])
        return path

    def _text_tif(self):
        path = self.path("text.tif")
        with open(path, "w", encoding="utf-8") as fh:
            fh.write("this is a text file, not a GeoTIFF\n")
        return path

    def _jpeg(self):
        """A camera-like JPEG frame: no CRS, no world file."""
        import cv2

        path = self.path("frame.jpg")
        cv2.imencode(".jpg", self._grey(), [cv2.IMWRITE_JPEG_QUALITY, 95])[1].tofile(path)
        return path

    def _no_crs(self):
        return self._render("no_crs.tif", crs=None)

    def _identity(self):
        """A CRS, but the identity geotransform (what GDAL reports for a raster without one)."""
        return self._set_transform(self._render("identity.tif"), (1.0, 0.0, 0.0, 0.0, 1.0, 0.0))

    def _rotated(self):
        return self._set_transform(self._render("rotated.tif"), self.AFFINES["rotated"])

    def _sheared(self):
        return self._set_transform(self._render("sheared.tif"), self.AFFINES["sheared"])

    def _uint16(self):
        return self._render("uint16.tif", dtype="uint16")

    def _float_nan(self):
        """One float32 band; NaN over CUT_BOX (no nodata value: NaN alone marks the hole)."""
        import numpy as np
        import rasterio
        from rasterio.windows import Window

        path = self._render("float_nan.tif", dtype="float32", bands=1)
        c0, r0, c1, r1 = self.CUT_BOX
        with rasterio.open(path, "r+") as dst:
            dst.write(np.full((r1 - r0, c1 - c0), np.nan, np.float32), 1, window=Window(c0, r0, c1 - c0, r1 - r0))
        return path

    def _one_band(self):
        return self._render("one_band.tif", bands=1)

    def _rgba(self):
        """RGB with an alpha band, transparent over CUT_BOX."""
        return self._render("rgba.tif", nodata_box=self.CUT_BOX)

    def _palette(self):
        """One palette band whose indexes are a shuffle of the grey levels: only the table shows the scene."""
        import numpy as np
        import rasterio

        perm = np.random.default_rng(7).permutation(256)  # index -> grey level
        path = self._write("palette.tif", np.argsort(perm)[self._grey()].astype("uint8"), photometric="palette")
        with rasterio.open(path, "r+") as dst:
            dst.write_colormap(1, {i: (int(perm[i]),) * 3 + (255,) for i in range(256)})
        return path

    def _all_nodata(self):
        import numpy as np

        return self._write("all_nodata.tif", np.zeros((self.SIZE, self.SIZE), "uint8"), nodata=0)

    def _tiny(self):
        """16 px square: smaller than the template at every default scale (44, 33 and 22 px)."""
        return self._render("tiny.tif", width=16, height=16, shapes=())

    def _big(self):
        return self._render("big.tif", shapes=self.big_targets)

    def _big_template(self):
        from gcp_detect.gcp_plugin import synthetic

        path = self.path("big80.png")
        synthetic.write_template(path, self.BIG_PX)
        return path

    def _blank_template(self):
        import cv2
        import numpy as np

        path = self.path("blank.png")
        cv2.imencode(".png", np.full((self.TARGET_PX, self.TARGET_PX), 128, np.uint8))[1].tofile(path)
        return path

    def _broken_template(self):
        """The template PNG cut in half."""
        with open(self.get("template"), "rb") as fh:
            data = fh.read()
        path = self.path("broken.png")
        with open(path, "wb") as fh:
            fh.write(data[: len(data) // 2])
        return path


@pytest.fixture(scope="session")
def bad_inputs(tmp_path_factory):
    """:class:`BadInputs` in a session folder."""
    return BadInputs(tmp_path_factory.mktemp("bad_inputs"))


# --- TLS certificates for the Dask tests (issue 15): made in the test, never stored


class TlsCerts:
    """A CA (``ca``) and one certificate for 127.0.0.1 / localhost it signs (``cert``, ``key``): PEM files."""

    def __init__(self, ca, cert, key):
        self.ca, self.cert, self.key = ca, cert, key

    def security(self):
        """A ``distributed.security.Security`` for a scheduler and workers that speak TLS only."""
        from distributed.security import Security

        return Security(tls_ca_file=self.ca, tls_scheduler_cert=self.cert, tls_scheduler_key=self.key,
                        tls_worker_cert=self.cert, tls_worker_key=self.key, tls_client_cert=self.cert,
                        tls_client_key=self.key, require_encryption=True)

    def client_config(self) -> dict:
        """Dask's security configuration of a client, as DASK_DISTRIBUTED__COMM__TLS__... variables set it."""
        return {"distributed.comm.tls.ca-file": self.ca, "distributed.comm.tls.client.cert": self.cert,
                "distributed.comm.tls.client.key": self.key, "distributed.comm.require-encryption": True}


@pytest.fixture(scope="session")
def tls_certs(tmp_path_factory):
    x509 = pytest.importorskip("cryptography.x509", reason="cryptography is not installed: no certificates to make")
    import datetime
    import ipaddress

    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import NameOID

    def certificate(subject, issuer, public_key, signing_key, ca):
        now = datetime.datetime.now(datetime.timezone.utc)
        builder = (x509.CertificateBuilder().subject_name(subject).issuer_name(issuer).public_key(public_key)
                   .serial_number(x509.random_serial_number()).not_valid_before(now - datetime.timedelta(minutes=5))
                   .not_valid_after(now + datetime.timedelta(days=1))
                   .add_extension(x509.BasicConstraints(ca=ca, path_length=None), critical=True))
        if not ca:
            builder = builder.add_extension(x509.SubjectAlternativeName(
                [x509.DNSName("localhost"), x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]), critical=False)
        return builder.sign(signing_key, hashes.SHA256())

    folder = tmp_path_factory.mktemp("tls")
    ca_key, key = ec.generate_private_key(ec.SECP256R1()), ec.generate_private_key(ec.SECP256R1())
    ca_name = x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "gcp-detect test CA")])
    ca = certificate(ca_name, ca_name, ca_key.public_key(), ca_key, True)
    leaf = certificate(x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, "127.0.0.1")]), ca_name, key.public_key(),
                       ca_key, False)
    paths = folder / "ca.pem", folder / "cert.pem", folder / "key.pem"
    paths[0].write_bytes(ca.public_bytes(serialization.Encoding.PEM))
    paths[1].write_bytes(leaf.public_bytes(serialization.Encoding.PEM))
    paths[2].write_bytes(key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                           serialization.NoEncryption()))
    return TlsCerts(*(str(p) for p in paths))
