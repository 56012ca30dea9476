"""The one rule of what is control (gcp_plugin.control): validated and not rejected, or review and accepted."""

import pytest
from gcp_detect.gcp_plugin.associate import Association, Match
from gcp_detect.gcp_plugin.control import (
    AS_REVIEW,
    AS_VALIDATED,
    Row,
    is_control,
    parse_accept,
    select_control,
)
from gcp_detect.gcp_plugin.errors import InputError
from gcp_detect.gcp_plugin.records import Detection
from gcp_detect.gcp_plugin.survey import SurveyPoint

FIELDS = ("file", "status", "reason", "accept", "note")


@pytest.mark.parametrize("status, accept, expected", [
    ("validated", None, True), ("validated", True, True), ("validated", False, False),
    ("review", True, True), ("review", None, False), ("review", False, False),
])
def test_is_control(status, accept, expected):
    assert is_control(status, accept) is expected


@pytest.mark.parametrize("value, expected", [
    (None, None), ("", None), ("  ", None), (True, True), (False, False), (1, True), (0, False), (1.0, True),
    ("true", True), ("TRUE", True), ("yes", True), ("t", True), ("1", True),
    ("false", False), ("False", False), ("no", False), ("0", False), ("f", False),
])
def test_accept_is_read_strictly(value, expected):
    assert parse_accept(value, "here") is expected


@pytest.mark.parametrize("value", ["maybe", "ok", 2, 0.5, "tru"])
def test_a_doubtful_accept_is_refused(value):
    with pytest.raises(InputError, match=r"^layer 'R', feature 4: accept is"):
        select_control("layer 'R'", FIELDS, [Row(4, "review", value)], AS_REVIEW)


def test_review_layer_rows_not_accepted_are_skipped():
    rows = [Row(1, "review", True, "low_confidence"), Row(2, "review", None, "nodata"), Row(3, "review", "false"),
            Row(4, "validated", None), Row(5, "validated", False)]
    sel = select_control("layer 'R'", FIELDS, rows, AS_REVIEW)
    assert [r.key for r in sel.taken] == [1, 4]
    assert [r.key for r in sel.not_accepted] == [2, 3]
    assert [r.key for r in sel.rejected] == [5]
    assert sel.taken[0].accept is True and sel.not_accepted[1].accept is False


def test_review_rows_given_as_validated_refuse_the_layer():
    rows = [Row(1, "validated", None), Row(7, "review", None, "residual_exceeds_budget", "P0"), Row(8, "review", "")]
    with pytest.raises(InputError) as err:
        select_control("layer 'Markers for review' (VALIDATED)", FIELDS, rows, AS_VALIDATED)
    message = str(err.value)
    assert message.startswith("layer 'Markers for review' (VALIDATED) is given as the validated markers")
    assert "2 review rows nobody accepted (feature 7, P0, residual_exceeds_budget, ...)" in message
    assert "\n" not in message


def test_accepted_review_rows_may_be_given_as_validated():
    rows = [Row(1, "validated", None), Row(2, "review", True), Row(3, "validated", False)]
    sel = select_control("L", FIELDS, rows, AS_VALIDATED)
    assert [r.key for r in sel.taken] == [1, 2] and [r.key for r in sel.rejected] == [3]


@pytest.mark.parametrize("names, missing", [
    (("name", "x", "y"), "no 'status' and no 'accept' field"),
    (("status", "reason"), "no 'accept' field"),
    (("accept",), "no 'status' field"),
])
def test_a_table_without_the_decision_fields_is_refused(names, missing):
    with pytest.raises(InputError, match=f"^layer 'gcps': {missing}, so it is not a marker layer"):
        select_control("layer 'gcps'", names, [], AS_VALIDATED)


@pytest.mark.parametrize("status", [None, "", "rejected", "validate", 1])
def test_an_unknown_status_is_refused(status):
    with pytest.raises(InputError, match=r"^L, feature 3: status .* neither validated nor review"):
        select_control("L", FIELDS, [Row(1, "validated", None), Row(3, status, True)], AS_REVIEW)


def test_status_is_read_without_case_or_spaces():
    sel = select_control("L", FIELDS, [Row(1, " Validated ", None), Row(2, "REVIEW", "yes")], AS_VALIDATED)
    assert [(r.status, r.accept) for r in sel.taken] == [("validated", None), ("review", True)]


def test_engine_exports_take_the_control_only():
    def match(status):
        d = Detection(file="a.tif", pixel=(1.0, 2.0), score=0.9, scale=1.0, template="t", status=status)
        return Match(SurveyPoint("P", 0.0, 0.0, None, 0), d, 0.0, 0.0, 0.0, False)

    a = Association(matches=[match("validated"), match("review"), match("validated")], missing=[], unmatched=[],
                    crs="EPSG:32633", height_kind=None)
    assert [m.detection.status for m in a.exportable] == ["validated", "validated"]
