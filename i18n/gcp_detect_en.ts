<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
    <context>
        <name>AccuracyReportAlgorithm</name>
        <message>
            <location filename="../processing/accuracy_report.py" line="15" />
            <source>Accuracy report</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="16" />
            <source>Control</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="18" />
            <source>HTML report of the control's accuracy against the survey: RMSE x, y and radial, mean and max error, the NSSDA 95 % horizontal accuracy (1.7308 x RMSE_r), a per-point table, an image chip with a crosshair for every marker and a residual vector plot (PNGs beside the HTML).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="25" />
            <source>Validated markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="26" />
            <source>The VALIDATED layer of Detect GCP targets (run with surveyed GCPs).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="27" />
            <source>Reviewed markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="29" />
            <source>The edited REVIEW layer: markers ticked 'accept' are included.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="30" />
            <source>Title</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="31" />
            <source>Title of the report page.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="32" />
            <source>HTML files (*.html)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="32" />
            <source>Report</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="33" />
            <source>The HTML file; its PNGs are written beside it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="45" />
            <source>{n} points, RMSE radial {r} m, NSSDA 95 % {a} m</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>DetectTargetsAlgorithm</name>
        <message>
            <location filename="../processing/base.py" line="112" />
            <source>Detection</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="74" />
            <source>Detect GCP targets</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="75" />
            <source>Finds ground control point targets in georeferenced orthophotos by normalised cross-correlation with a template image, tile by tile (memory stays bounded), and ties every hit to map coordinates in one projected target CRS.&lt;br&gt;&lt;br&gt;&lt;b&gt;VALIDATED&lt;/b&gt; holds markers that passed every check; &lt;b&gt;REVIEW&lt;/b&gt; holds every doubtful hit with a reason (no_georeference, nodata, candidate_flood, out_of_crs_area, outside_aoi). The audit JSON records parameters, input hashes, library versions and every detection; the CSV lists the validated markers.&lt;br&gt;&lt;br&gt;Pixel coordinates are continuous, (0, 0) at the top-left corner of the top-left pixel.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="88" />
            <source>Input rasters</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="89" />
            <source>One or more orthophotos (GeoTIFF or any GDAL raster file). A raster without CRS is still searched; its hits go to REVIEW with reason no_georeference.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="93" />
            <source>Target template (image or folder)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="95" />
            <source>An image of one target, cut so that the target centre is the image centre; or a folder of such images (each is matched). When given it wins over the built-in target type.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="99" />
            <source>Built-in target type</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="101" />
            <source>A built-in target searched when no template is given (no crop needed); the coded types (ArUco, AprilTag 36h11) read each marker's ID and name the GCP after it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="105" />
            <source>Built-in target size</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="107" />
            <source>Side of the built-in target, in the unit below: metres use each raster's ground sample distance.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="110" />
            <source>Target size unit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="110" />
            <source>metres</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="110" />
            <source>pixels</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="112" />
            <source>Unit of the built-in target size.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="115" />
            <source>GCP name of a coded marker</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="116" />
            <source>Pattern of the GCP name given to a coded marker; {id} is replaced by its ID.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="119" />
            <source>Coded marker id to GCP name (CSV)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="121" />
            <source>CSV with a marker id and a GCP name per row; wins over the pattern.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="124" />
            <source>Search any yaw</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="125" />
            <source>Find targets at any heading (the matched angle is reported); off searches axis-aligned targets only.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="128" />
            <source>Target CRS</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="129" />
            <source>Projected CRS of the markers. Default: the raster's CRS when it is projected, else the UTM zone at the raster's centre. Geographic CRSs are refused.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="133" />
            <source>Area of interest</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="134" />
            <source>Optional polygons; markers outside them go to REVIEW with reason outside_aoi.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="137" />
            <source>Tile size (px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="139" />
            <source>Side of the square tiles read at once. Peak memory grows with its square.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="142" />
            <source>Tile overlap (px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="144" />
            <source>Overlap between neighbouring tiles, so no target is cut at a seam. Empty: what the largest template footprint needs with its verification window (at least 64 px; 256 px for coded targets). A value that is too small is refused.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="149" />
            <source>Parallel tiles</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="151" />
            <source>Tiles read and matched at once; each has its own dataset handle. Results do not depend on it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="155" />
            <source>Dask scheduler</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="156" />
            <source>Address of a Dask scheduler (tcp://host:8786): the tiles run on its workers instead of here, with the same results. Every worker needs the engine (see the README) and must read the rasters under the same paths; only paths and parameters are sent, never pixels. Empty: run here.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="161" />
            <source>Minimum correlation</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="163" />
            <source>Floor of the cut-off on the correlation score. Raising it cuts false positives, risks misses.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="167" />
            <source>Adaptive cut-off k (sigma)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="169" />
            <source>Cut-off = max(minimum correlation, mean + k x std of the correlation surface). Raise to 2-2.5 when a tile floods with candidates.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="173" />
            <source>Template scales</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="175" />
            <source>Scale factors of the template, comma separated (1.0,0.75,0.5), or a range MIN:MAX (0.6:1.6) searched in steps of about 12 %.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="179" />
            <source>Project id</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="180" />
            <source>Project identifier written into the audit log.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="183" />
            <source>Surveyed GCPs (CSV)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="184" />
            <source>CSV of surveyed points: name, easting/northing (or lon/lat), height; comma, semicolon or tab, decimal comma allowed. Each validated marker is tied to one point, its residual measured.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="188" />
            <source>CRS of the surveyed GCPs</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="189" />
            <source>CRS of the survey's coordinates (lon/lat columns default to EPSG:4326).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="192" />
            <source>Survey heights are</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="193" />
            <source>ellipsoidal</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="193" />
            <source>not declared</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="193" />
            <source>orthometric</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="194" />
            <source>Carried, unchanged in value and labelled, into every export.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="197" />
            <source>Match radius (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="199" />
            <source>Largest distance between a marker and the surveyed point it is tied to.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="202" />
            <source>Residual budget (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="204" />
            <source>A marker whose residual exceeds this goes to REVIEW (residual_exceeds_budget).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="207" />
            <source>Surveyed GCPs (point layer)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="209" />
            <source>Surveyed points as a point layer, instead of the CSV (give one of the two). The layer's CRS is the survey's (the CRS of the surveyed GCPs is ignored); heights are labelled as above.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="213" />
            <source>GCP name field</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="215" />
            <source>Field of the GCP layer holding the point names (unique, not empty). Default 'name'; when the layer has no such field, a field called label, point, gcp, id, ... is taken.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="219" />
            <source>GCP height field</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="221" />
            <source>Numeric field of the GCP layer holding the heights. Empty: the geometry's Z when the layer has Z, else the points carry no height.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="225" />
            <location filename="../processing/detect_targets.py" line="245" />
            <source>Validated markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="226" />
            <source>Markers that passed every check, in the target CRS.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="229" />
            <location filename="../processing/detect_targets.py" line="246" />
            <source>Markers for review</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="230" />
            <source>Doubtful hits with the reason in field 'reason'; fields accept and note are for the operator.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="233" />
            <source>Surveyed GCPs not found</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="235" />
            <source>Surveyed points found in no raster, at their surveyed position (with GCPS only).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="238" />
            <source>Audit log</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="238" />
            <source>JSON files (*.json)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="239" />
            <source>Audit JSON: summary, parameters, inputs with SHA-256, versions, every detection.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="242" />
            <source>CSV files (*.csv)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="242" />
            <source>Export CSV</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="243" />
            <source>Validated markers as CSV (image_path, pixel_x, pixel_y, projected_x, projected_y, confidence, ...).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="247" />
            <source>Target CRS used</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="257" />
            <location filename="../processing/detect_targets.py" line="285" />
            <source>no input raster given</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="259" />
            <source>Incorrect parameter value for {name}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="278" />
            <source>an input raster layer could not be loaded</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="332" />
            <source>the AOI layer holds no polygon</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="351" />
            <source>no input could be processed: </source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="355" />
            <source>cancelled</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="371" />
            <source>could not write a marker to {key}: {error}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="384" />
            <source>{v} validated, {r} for review; target CRS {crs}; audit {audit}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="399" />
            <source>surveyed GCPs given twice: as a CSV (GCPS) and as a point layer (GCPS_LAYER); give one of the two</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="413" />
            <source>{label}: no GCP name field '{wanted}' (fields: {listing}); choose GCPS_NAME_FIELD</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="417" />
            <source>GCPS_CRS is ignored for a GCP layer: its own CRS is the survey's</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="421" />
            <source>{n} surveyed GCPs from {label} (names from '{field}', CRS {crs})</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>ExportMarkersAlgorithm</name>
        <message>
            <location filename="../processing/export_markers.py" line="18" />
            <source>Agisoft Metashape (reference + marker projections)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="18" />
            <source>OpenDroneMap gcp_list.txt</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="19" />
            <source>Pix4D (GCPs + image marks)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="19" />
            <source>QGIS Georeferencer .points</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="24" />
            <source>Export markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="25" />
            <source>Control</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="27" />
            <source>Writes the control for the photogrammetry engine from VALIDATED and the operator's edited REVIEW layer: review markers ticked &lt;b&gt;accept&lt;/b&gt; are included, moved points are turned back into pixel coordinates through the raster's inverse geotransform and their residuals re-measured. Every operator decision (accept, note, move, who, when) goes into the audit log written beside it. For an orthophoto run the image coordinates refer to the orthophoto.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="36" />
            <source>Validated markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="37" />
            <source>The VALIDATED layer of Detect GCP targets.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="38" />
            <source>Reviewed markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="40" />
            <source>The REVIEW layer after the operator's edits: ticked 'accept' markers are exported.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="41" />
            <source>Format</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="43" />
            <source>The photogrammetry engine to write for.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="44" />
            <source>Project id</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="45" />
            <source>Prefix of the file names when OUTPUT is a folder.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="46" />
            <source>Output file, or folder for two-file formats</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="47" />
            <source>The file to write (ODM, .points); Metashape and Pix4D write two files into this folder.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="48" />
            <source>Export audit log</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="49" />
            <source>JSON files (*.json)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="50" />
            <source>What was exported, from which decisions, with the files' SHA-256.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="84" />
            <source>no marker to export</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="85" />
            <source>{n} markers written as {fmt}</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>GcpDetect</name>
        <message>
            <location filename="../processing/base.py" line="58" />
            <source>GCP Detect needs OpenCV in QGIS's Python. Debian/Ubuntu: apt install python3-opencv; Windows (OSGeo4W shell) or macOS: python -m pip install opencv-python-headless</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="94" />
            <source>an input raster layer could not be loaded</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="97" />
            <source>{name}: not a file-based raster (provider {provider}); save it as GeoTIFF first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="103" />
            <source>{path}: raster file not found</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/provider.py" line="28" />
            <source>GCP Detect</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/styles.py" line="27" />
            <source>style {qml} could not be applied: {message}</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>MakeTargetAlgorithm</name>
        <message>
            <location filename="../processing/make_target.py" line="19" />
            <source>Make target image</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="20" />
            <source>Targets</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="22" />
            <source>Renders one of the built-in GCP targets as an 8-bit grey image: to print and lay out in the field, or to use as the TEMPLATE of Detect GCP targets. The target centre is the image centre.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="29" />
            <source>Target type</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="31" />
            <source>Which built-in target to draw.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="34" />
            <source>Target side (px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="36" />
            <source>Side of the target in pixels (for printing: the print resolution times the side in inches).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="39" />
            <source>Light margin (px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="41" />
            <source>Light margin drawn around the target on every side.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="44" />
            <source>Target image</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="45" />
            <source>PNG (*.png);;TIFF (*.tif *.tiff)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="46" />
            <source>The image file to write (PNG or TIFF).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="65" />
            <source>{path}: the image could not be encoded</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="68" />
            <source>{kind}, {size} px, written to {path}</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>VerifyRunAlgorithm</name>
        <message>
            <location filename="../processing/verify_run.py" line="17" />
            <source>Verify detection run</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="18" />
            <source>Quality control</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="20" />
            <source>Reads the audit JSON of a detection run and fails when the log is missing, holds no detection, exports a marker that is not validated, exports a residual over the budget, mixes target CRSs, or when an export it lists is missing or was changed after the run.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="28" />
            <source>Audit log</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="29" />
            <source>The audit JSON written by Detect GCP targets.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="32" />
            <source>Residual budget (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="34" />
            <source>Largest residual, in metres, an exported marker may have. Unknown residuals (no survey) pass.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="36" />
            <source>Summary</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="44" />
            <source>Verification failed: {reason}</source>
            <translation type="unfinished" />
        </message>
    </context>
</TS>
