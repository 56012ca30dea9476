# GCP Detect — `make help` lists the targets. `make demo` and `make test` do their own set-up.
SHELL := /bin/bash
PY := .venv/bin/python
BUILD := build
PKGROOT := $(BUILD)/pkgroot
# Tests and the demo never read a developer's QGIS settings: they get a home of their own.
TEST_ENV := QT_QPA_PLATFORM=offscreen HOME=$(CURDIR)/$(BUILD)/home XDG_RUNTIME_DIR=$(CURDIR)/$(BUILD)/runtime \
	QGIS_CUSTOM_CONFIG_PATH=$(CURDIR)/$(BUILD)/home/qgis-profile PYTHONDONTWRITEBYTECODE=1

.PHONY: help setup demo test test-engine test-qgis340 lint package check-package translations styles model clean

help:  ## list the targets
	@grep -E '^[a-z0-9-]+:.*## ' $(MAKEFILE_LIST) | awk -F':.*## ' '{printf "  make %-12s %s\n", $$1, $$2}'

setup: .venv/.setup-done  ## install Debian packages (when missing), .venv and pinned pip packages

.venv/.setup-done: tools/setup.sh requirements-dev.txt constraints.txt
	bash tools/setup.sh
	touch $@

# A relative link, so it also holds where the work tree is mounted elsewhere (test-qgis340's chroot).
$(PKGROOT)/gcp_detect:
	mkdir -p $(PKGROOT) $(BUILD)/home $(BUILD)/runtime
	chmod 700 $(BUILD)/runtime
	ln -sfn ../.. $@


package: setup  ## build dist/gcp_detect.zip (plugin under gcp_detect/, no tests or dev files)
	$(PY) tools/package.py dist/gcp_detect.zip

check-package: package  ## check dist/gcp_detect.zip as the QGIS plugin repository does (metadata, icon, licence, sizes)
	$(PY) tools/check_package.py dist/gcp_detect.zip --changelog CHANGELOG.md

translations: setup  ## extract every tr() string into i18n/gcp_detect_en.ts; compile i18n/*.ts to .qm when lrelease is there
	$(PY) tools/extract_strings.py -o i18n/gcp_detect_en.ts
	@if command -v lrelease >/dev/null; then lrelease -silent i18n/*.ts; else echo "translations: no lrelease (apt install qttools5-dev-tools), .qm files not built"; fi

demo: setup package $(PKGROOT)/gcp_detect  ## render a sample orthophoto and run gcp:detecttargets on it with qgis_process
	$(TEST_ENV) $(PY) tools/demo.py --zip dist/gcp_detect.zip --out demo-output

test: setup $(PKGROOT)/gcp_detect  ## run the whole test suite (engine, Processing, qgis_process, model)
	$(TEST_ENV) .venv/bin/pytest tests -q $(PYTEST_ARGS)

test-qgis340:  ## the whole suite on QGIS 3.40 LTR in a Debian 13 chroot it builds (debootstrap, cached; root)
	bash tools/qgis340.sh $(PYTEST_ARGS)

test-engine: setup $(PKGROOT)/gcp_detect  ## only the engine tests (no QGIS)
	$(TEST_ENV) .venv/bin/pytest tests/gcp_plugin -q $(PYTEST_ARGS)

lint: setup  ## ruff over the whole tree; flake8-qgis (QGS rules) and tools/check_qt6.py over the plugin code (Qt6 / QGIS 4)
	.venv/bin/ruff check .
	.venv/bin/flake8 processing review plugin.py __init__.py gcp_plugin
	QT_QPA_PLATFORM=offscreen $(PY) tools/check_qt6.py processing review plugin.py __init__.py gcp_plugin

styles: setup $(PKGROOT)/gcp_detect  ## regenerate resources/styles/*.qml from tools/make_styles.py
	$(TEST_ENV) $(PY) tools/make_styles.py

model: setup $(PKGROOT)/gcp_detect  ## regenerate resources/models/detect_and_verify.model3
	$(TEST_ENV) $(PY) tools/make_model.py

clean:  ## remove build products (keeps .venv)
	rm -rf $(BUILD) dist demo-output
