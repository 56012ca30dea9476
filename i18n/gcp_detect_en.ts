<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
    <context>
        <name>AccuracyReportAlgorithm</name>
        <message>
            <location filename="../processing/accuracy_report.py" line="21" />
            <source>Accuracy report</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="22" />
            <source>Control</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="24" />
            <source>HTML report of the control's accuracy against the survey: RMSE x, y and radial, mean and max error, the NSSDA 95 % horizontal accuracy (1.7308 x RMSE_r), a per-point table, an image chip with a crosshair for every marker and a residual vector plot (PNGs beside the HTML).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="32" />
            <source>Title</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="33" />
            <source>Title of the report page.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="34" />
            <source>HTML files (*.html)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="34" />
            <source>Report</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="35" />
            <source>The HTML file; its PNGs are written beside it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/accuracy_report.py" line="45" />
            <source>{n} points, RMSE radial {r} m, NSSDA 95 % {a} m</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="479" />
            <source>The VALIDATED layer of Detect GCP targets (run with surveyed GCPs); required. A layer holding review rows nobody accepted (such as REVIEW) is refused.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="483" />
            <source>The edited REVIEW layer: markers ticked 'accept' are included.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="487" />
            <source>Validated markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="489" />
            <source>Reviewed markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="498" />
            <source>{label} is given as VALIDATED and as REVIEW; give each layer once</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>DetectFramesAlgorithm</name>
        <message>
            <location filename="../processing/base.py" line="209" />
            <source>Detection</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="71" />
            <source>Detect GCPs in raw frames</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="99" />
            <source>Finds every surveyed GCP in every raw drone frame (JPEG, TIFF) that sees it, without an orthophoto: each frame's camera pose is read from its EXIF GPS and DJI XMP tags, every GCP is projected into it and searched only in the window the pose uncertainties allow; a robust fit per frame ties detections to GCPs.&lt;br&gt;&lt;br&gt;&lt;b&gt;OBSERVATIONS&lt;/b&gt;: validated observations, one row per GCP per frame. &lt;b&gt;REVIEW&lt;/b&gt;: doubtful ones, with the predicted position, the reason and a chip image. &lt;b&gt;MISSING&lt;/b&gt;: surveyed GCPs with no validated observation in any frame. Pixel positions refer to the stored pixel grid, (0, 0) the top-left corner of the top-left pixel (the EXIF orientation is reported, never applied). The point geometry is where the raw pose puts the observation on the ground: for display only, off by the frame's GNSS error; the pixel attributes are the measurement.&lt;br&gt;&lt;br&gt;The audit JSON, the CSVs, the chips and the exports (OpenDroneMap gcp_list.txt with several observations per GCP, Metashape, Pix4D) are written together into the output folder, named after the project id. A frame that cannot be used (no GPS, no focal length, damaged) is reported and listed in the audit; the other frames go on. In REVIEW, correct pixel_x / pixel_y where needed and tick accept, then run Export markers with OBSERVATIONS and REVIEW.&lt;br&gt;&lt;br&gt;&lt;b&gt;Frames without poses&lt;/b&gt; (no GPS tags: older cameras, kites, poles; POSES auto or no): each frame is searched whole, and its targets are named by the layout of the survey alone, a frame with three or more targets on its own, the others through the frames they overlap (features matched between frames). A name is given only when the fit that gives it is unique and its residuals are small; the others go to REVIEW with the reason (ambiguous_match, not_enough_geometry, frame_not_connected, ...) and the candidate names. Give the target size in metres with a rough GSD (or the flight height and camera), or a size in pixels with SCALES. The point geometry is then where the frame's fit puts the detection on the ground.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="124" />
            <source>CSV of surveyed points: name, easting/northing (or lon/lat), height. Needed (or the point layer below): the GCPs are what is searched for.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="128" />
            <source>Surveyed points as a point layer, instead of the CSV (give one of the two); its own CRS is the survey's.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="131" />
            <source>Field of the GCP layer holding the point names. Default 'name'; else a field called label, point, gcp, id, ... is taken.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="135" />
            <source>Numeric field of the GCP layer holding the heights. Empty: the geometry's Z when the layer has Z.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="136" />
            <source>An image of one target, centred; or a folder of such images. Wins over the built-in target type; the target size below is still needed.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="140" />
            <source>The built-in target searched when no template is given: checkerboard, checkerboard_border, cross_square, cross, ring; the coded types (aruco_4x4_50, aruco_4x4_100, aruco_5x5_100, aruco_6x6_250, aruco_original, apriltag_36h11) read each marker's ID as the GCP name. Give the name (TARGET_TYPE=cross).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="145" />
            <source>Target size</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="146" />
            <source>Side of the target on the ground, in metres: the camera height and focal length turn it into pixels per frame. Needed except for coded targets. Frames without poses also take pixels (with SCALES).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="150" />
            <source>m (metres on the ground: needed for frames with poses) or px (frames without poses only).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="151" />
            <source>Find targets at any heading in the image; off searches axis-aligned targets only.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="152" />
            <source>Parallel frames</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="153" />
            <source>Frames processed at once (each is decoded once, in full: memory grows with it). Results do not depend on it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="157" />
            <source>Address of a Dask scheduler: tls://host:8786 (certificates from Dask's security configuration), or tcp://host:8786 on a trusted network only. The frames run on its workers, which need the engine and the frames under the same paths. Empty: run here.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="162" />
            <source>Observations for review</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="163" />
            <source>Doubtful observations and unassigned detections: predicted_x/predicted_y, reason, chip (a PNG around the detection). Correct pixel_x/pixel_y where needed and tick accept, then run Export markers.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="167" />
            <source>Surveyed GCPs not observed</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="168" />
            <source>Surveyed GCPs without a validated observation in any frame, at their surveyed position.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="169" />
            <source>Prefix of every file written into the output folder, and written into the audit log.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="170" />
            <source>How far the camera position in the tags may be off horizontally; it widens every search window.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="171" />
            <source>How far the camera height may be off; it widens the windows and the range of target sizes.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="172" />
            <source>How far the heading may be off (gimbal yaw). Frames with a heading only (no gimbal angles) use at least 15 deg.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="175" />
            <source>How far the gimbal pitch and roll may be off. Frames without gimbal angles use at least 10 deg.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="180" />
            <source>Raw frames (JPEG, TIFF)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="182" />
            <source>The frame files. Give these, a folder below, or both (a frame listed twice is searched once). A frame that cannot be used is reported and the others go on.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="186" />
            <source>Folder of raw frames</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="188" />
            <source>A folder whose JPEG and TIFF files (one level, not sub-folders) are all searched, with the files above.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="193" />
            <source>Camera height from</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="194" />
            <source>auto prefers DJI's RelativeAltitude plus the take-off height (absolute altitudes are often in another vertical datum than the survey); relative uses XMP RelativeAltitude plus the take-off height; absolute uses XMP AbsoluteAltitude, else EXIF GPSAltitude.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="199" />
            <source>Take-off height (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="201" />
            <source>Ground height of the take-off point, in the survey's heights, for relative altitudes. Empty: the survey's median height.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="205" />
            <source>Local CRS</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="206" />
            <source>Projected CRS to work in and of the output layers. Default: the survey's CRS when projected, else its UTM zone.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="210" />
            <source>GNSS horizontal uncertainty (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="212" />
            <source>Altitude uncertainty (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="213" />
            <source>Yaw uncertainty (deg)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="214" />
            <source>Pitch/roll uncertainty (deg)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="223" />
            <source>Exports</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="224" />
            <source>Control files written with the run, from the validated observations: odm (OpenDroneMap gcp_list.txt, one line per observation), metashape (reference + marker projections), pix4d (GCPs + image marks); several allowed (EXPORTS=odm,pix4d). Skipped, with a warning, when no observation is validated (review the run and use Export markers).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="230" />
            <location filename="../processing/detect_frames.py" line="377" />
            <source>Observations</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="231" />
            <source>Validated observations, one row per GCP per frame: pixel_x/pixel_y in the frame, the tied GCP, score, sigma_px. The point is the raw pose's ground position: display only.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="236" />
            <source>Output folder</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="237" />
            <source>Receives PROJECT_ID_frames_audit.json, the observation, review and missing CSVs, the chips folder and the exports; a failed or cancelled run leaves earlier files as they were.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="240" />
            <source>Audit log</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="241" />
            <source>OpenDroneMap gcp_list.txt</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="242" />
            <source>Metashape reference</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="243" />
            <source>Metashape marker projections</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="244" />
            <source>Pix4D GCPs</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="245" />
            <source>Pix4D image marks</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="246" />
            <source>Validated observations</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="249" />
            <source>Frames that could not be used</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="250" />
            <source>Local CRS used</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="255" />
            <location filename="../processing/detect_frames.py" line="271" />
            <source>no frame given: give FRAMES (files) or FRAMES_FOLDER</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="268" />
            <source>{folder}: frames folder not found</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="276" />
            <source>raw frames need the target side in metres (TARGET_SIZE): the camera height and focal length turn it into pixels per frame</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="314" />
            <source>raw frames need the surveyed GCPs: give GCPS (a CSV) or GCPS_LAYER (a point layer)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="335" />
            <source>none of the {n} frames could be used; first reason: {reason}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="339" />
            <source>cancelled</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="341" />
            <source>no observation is validated: exports not written; review the run, then use Export markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="353" />
            <source>{folder}: output folder cannot be created ({error})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="361" />
            <source>{v} observations of {g} GCPs validated, {r} for review, {m} GCPs not observed, in {ok} of {n} frames; local CRS {crs}; audit {audit}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_frames.py" line="387" />
            <location filename="../processing/detect_frames.py" line="403" />
            <source>could not write a row to {key}: {error}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="129" />
            <source>Pattern of the GCP name given to a coded marker; {id} is replaced by its ID.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="130" />
            <source>CSV with a marker id and a GCP name per row; wins over the pattern.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="134" />
            <source>Target template (image or folder)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="136" />
            <source>Built-in target type</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="141" />
            <source>Target size unit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="143" />
            <source>GCP name of a coded marker</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="145" />
            <source>Coded marker id to GCP name (CSV)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="147" />
            <source>Search any yaw</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="196" />
            <source>Floor of the cut-off on the correlation score. Raising it cuts false positives, risks misses.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="197" />
            <source>Coarse cut-off = max(minimum correlation - 0.05, mean + k x std of the correlation surface), never above the minimum correlation. Places no more contrasted than the ground are not candidates, so textured ground needs no tuning here.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="213" />
            <source>Minimum correlation</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="217" />
            <source>Adaptive cut-off k (sigma)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="226" />
            <source>Dask scheduler</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="258" />
            <source>CRS of the survey's coordinates (lon/lat columns default to EPSG:4326).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="259" />
            <source>undeclared, ellipsoidal or orthometric: carried, unchanged in value and labelled, into every export.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="260" />
            <source>Largest distance between a marker and the surveyed point it is tied to.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="261" />
            <source>A marker whose residual exceeds this goes to REVIEW (residual_exceeds_budget).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="278" />
            <source>Surveyed GCPs (CSV)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="280" />
            <source>CRS of the surveyed GCPs</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="282" />
            <source>Survey heights are</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="285" />
            <source>Match radius (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="289" />
            <source>Residual budget (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="293" />
            <source>Surveyed GCPs (point layer)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="295" />
            <source>GCP name field</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="297" />
            <source>GCP height field</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="358" />
            <source>Project id</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="397" />
            <source>auto: a frame without a usable pose (no GPS position, heading or focal length in its tags) is searched whole and its targets are named by the layout of the survey (alone with three or more targets, else through the frames it overlaps); yes: such frames are skipped; no: every frame is named so, its tags ignored.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="403" />
            <source>Frames without poses: the rough ground sampling distance in m per pixel (right within a factor 1.5). With the target size in metres it gives the target size in pixels, and it prunes the naming. Empty: from the flight height below, else the template scales.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="408" />
            <source>Frames without poses, instead of the GSD: the flight height above the ground, m.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="409" />
            <source>With the flight height: the focal length of the camera, mm.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="410" />
            <source>With the flight height: the pixel pitch of the sensor, micrometres.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="411" />
            <source>Frames without poses and without a GSD: scale factors of the template (its size in pixels), comma separated, or a range MIN:MAX (0.6:1.7) searched in steps of about 1.3x.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="416" />
            <source>Frames without poses: how far a surveyed point may lie from its target, in metres, added to the naming's tolerances. A few centimetres for an RTK survey (0: the image tolerances only); 1 to 3 m for an averaged handheld GNSS position, at the cost of fewer names where targets are that close together.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="422" />
            <source>Frames without poses: where the search finds a weak hit (an oblique view's foreshortened target looks shorter along the tilt), search the frame again squeezed across (to 0.8 and 0.65 of its width), where such targets look square. A forward-tilted camera is assumed (its frame's rows along the horizon).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="430" />
            <source>Frames without poses</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="431" />
            <source>Rough GSD (m/px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="434" />
            <source>Flight height above ground (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="436" />
            <source>Focal length (mm)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="437" />
            <source>Pixel pitch (µm)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="440" />
            <source>Template scales</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="442" />
            <source>Survey tolerance (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="445" />
            <source>Search oblique frames again squeezed</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>DetectTargetsAlgorithm</name>
        <message>
            <location filename="../processing/base.py" line="209" />
            <source>Detection</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="54" />
            <source>Detect GCP targets</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="71" />
            <source>Finds ground control point targets in georeferenced orthophotos by normalised cross-correlation with a template image, tile by tile (memory stays bounded), and ties every hit to map coordinates in one projected target CRS.&lt;br&gt;&lt;br&gt;&lt;b&gt;VALIDATED&lt;/b&gt; holds markers that passed every check; &lt;b&gt;REVIEW&lt;/b&gt; holds every doubtful hit with a reason (all listed below). The loaded layers are named after the project id and the input. A template cut from imagery with ground around the target is reduced to the target itself (and replaced by the built-in model when it shows a built-in kind); the audit says what was used. The audit JSON records parameters, input hashes, library versions and every detection; the CSV lists the validated markers.&lt;br&gt;&lt;br&gt;Pixel coordinates are continuous, (0, 0) at the top-left corner of the top-left pixel.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="87" />
            <source>Input rasters</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="88" />
            <source>One or more orthophotos (GeoTIFF or any GDAL raster file). A raster without CRS is still searched; its hits go to REVIEW with reason no_georeference.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="93" />
            <source>Target CRS</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="94" />
            <source>Projected CRS of the markers. Default: the raster's CRS when it is projected, else the UTM zone at the raster's centre. Geographic CRSs are refused.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="98" />
            <source>Area of interest</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="100" />
            <source>Optional polygons; markers outside them go to REVIEW with reason outside_aoi.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="103" />
            <source>Tile size (px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="105" />
            <source>Side of the square tiles read at once. Peak memory grows with its square.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="108" />
            <source>Tile overlap (px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="110" />
            <source>Overlap between neighbouring tiles, so no target is cut at a seam. Empty: what the largest template footprint needs with its verification window (at least 64 px; 256 px for coded targets). A value that is too small is refused.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="117" />
            <source>Template scales</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="119" />
            <source>Scale factors of the template, comma separated (1.0,0.75,0.5), or a range MIN:MAX (0.6:1.6) searched in steps of about 1.3x.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="125" />
            <location filename="../processing/detect_targets.py" line="138" />
            <location filename="../processing/detect_targets.py" line="233" />
            <source>Validated markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="126" />
            <source>Markers that passed every check, in the target CRS.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="130" />
            <source>Audit log</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="131" />
            <source>JSON files (*.json)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="132" />
            <source>Audit JSON: summary, parameters, inputs with SHA-256, versions, every detection.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="135" />
            <source>CSV files (*.csv)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="135" />
            <source>Export CSV</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="136" />
            <source>Validated markers as CSV (image_path, pixel_x, pixel_y, projected_x, projected_y, confidence, ...).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="140" />
            <source>Target CRS used</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="147" />
            <location filename="../processing/detect_targets.py" line="173" />
            <source>no input raster given</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="166" />
            <source>an input raster layer could not be loaded</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="195" />
            <source>the AOI layer holds no polygon</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="209" />
            <source>no input could be processed: </source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="213" />
            <source>cancelled</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="230" />
            <source>could not write a marker to {key}: {error}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="249" />
            <source>{v} validated, {r} for review; target CRS {crs}; audit {audit}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/detect_targets.py" line="273" />
            <source>could not write a point to {key}: {error}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="115" />
            <source>An image of one target, cut so that the target centre is the image centre; or a folder of such images (each is matched). When given it wins over the built-in target type.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="119" />
            <source>A built-in target searched when no template is given (no crop needed): checkerboard (2x2, dark top-left), checkerboard_border (inside a light border), cross_square (black square, white cross), cross (white cross on dark ground), ring (bull's-eye); or a coded type that reads each marker's ID and names the GCP after it: aruco_4x4_50, aruco_4x4_100, aruco_5x5_100, aruco_6x6_250, aruco_original, apriltag_36h11. On the command line and in models give the name (TARGET_TYPE=cross).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="126" />
            <source>Built-in target size</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="127" />
            <source>Side of the built-in target, in the unit below: metres use each raster's ground sample distance.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="128" />
            <source>Unit of the built-in target size: px (pixels) or m (metres on the ground).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="129" />
            <source>Pattern of the GCP name given to a coded marker; {id} is replaced by its ID.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="130" />
            <source>CSV with a marker id and a GCP name per row; wins over the pattern.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="131" />
            <source>Find targets at any heading (the matched angle is reported); off searches axis-aligned targets only.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="134" />
            <source>Target template (image or folder)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="136" />
            <source>Built-in target type</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="141" />
            <source>Target size unit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="143" />
            <source>GCP name of a coded marker</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="145" />
            <source>Coded marker id to GCP name (CSV)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="147" />
            <source>Search any yaw</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="196" />
            <source>Floor of the cut-off on the correlation score. Raising it cuts false positives, risks misses.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="197" />
            <source>Coarse cut-off = max(minimum correlation - 0.05, mean + k x std of the correlation surface), never above the minimum correlation. Places no more contrasted than the ground are not candidates, so textured ground needs no tuning here.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="202" />
            <source>Parallel tiles</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="203" />
            <source>Tiles read and matched at once; each has its own dataset handle. Results do not depend on it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="204" />
            <source>Address of a Dask scheduler: tls://host:8786 (certificates from Dask's security configuration), or tcp://host:8786 on a trusted network only (a plain scheduler runs code from anyone who reaches its port). The tiles run on its workers instead of here, with the same results. Every worker needs the engine (see the README) and must read the rasters under the same paths; only paths and parameters are sent, never pixels. Empty: run here.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="213" />
            <source>Minimum correlation</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="217" />
            <source>Adaptive cut-off k (sigma)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="226" />
            <source>Dask scheduler</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="254" />
            <source>CSV of surveyed points: name, easting/northing (or lon/lat), height; comma, semicolon or tab, decimal comma allowed. Each validated marker is tied to one point, its residual measured.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="258" />
            <source>CRS of the survey's coordinates (lon/lat columns default to EPSG:4326).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="259" />
            <source>undeclared, ellipsoidal or orthometric: carried, unchanged in value and labelled, into every export.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="260" />
            <source>Largest distance between a marker and the surveyed point it is tied to.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="261" />
            <source>A marker whose residual exceeds this goes to REVIEW (residual_exceeds_budget).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="262" />
            <source>Surveyed points as a point layer, instead of the CSV (give one of the two). The layer's CRS is the survey's (the CRS of the surveyed GCPs is ignored); heights are labelled as above.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="266" />
            <source>Field of the GCP layer holding the point names (unique, not empty). Default 'name'; when the layer has no such field, a field called label, point, gcp, id, ... is taken.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="270" />
            <source>Numeric field of the GCP layer holding the heights. Empty: the geometry's Z when the layer has Z, else the points carry no height.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="278" />
            <source>Surveyed GCPs (CSV)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="280" />
            <source>CRS of the surveyed GCPs</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="282" />
            <source>Survey heights are</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="285" />
            <source>Match radius (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="289" />
            <source>Residual budget (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="293" />
            <source>Surveyed GCPs (point layer)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="295" />
            <source>GCP name field</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="297" />
            <source>GCP height field</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="355" />
            <source>Project identifier written into the audit log.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="358" />
            <source>Project id</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="372" />
            <source>Markers for review</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="373" />
            <source>Doubtful hits with the reason in field 'reason'; fields accept and note are for the operator.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="374" />
            <source>Surveyed GCPs not found</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="375" />
            <source>Surveyed points found in no raster, at their surveyed position (with GCPS only).</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>ExportMarkersAlgorithm</name>
        <message>
            <location filename="../processing/export_markers.py" line="28" />
            <source>Export markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="30" />
            <source>Control</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="32" />
            <source>Writes the control for the photogrammetry engine from VALIDATED and the operator's edited REVIEW layer: review markers ticked &lt;b&gt;accept&lt;/b&gt; are included, moved points are turned back into pixel coordinates through the raster's inverse geotransform and their residuals re-measured. Every operator decision (accept, note, move, who, when) goes into the audit log written beside it. For an orthophoto run the image coordinates refer to the orthophoto.&lt;br&gt;&lt;br&gt;&lt;b&gt;Raw frames&lt;/b&gt; (the OBSERVATIONS and REVIEW layers of Detect GCPs in raw frames): the pixel_x / pixel_y attributes are authoritative and the geometry is never read. Every observation is exported; a review row only when accept is ticked (with its pixel_x / pixel_y as the operator left them). One GCP twice in one frame is refused.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="44" />
            <source>The VALIDATED layer of Detect GCP targets, or the OBSERVATIONS layer of Detect GCPs in raw frames; required. A layer holding review rows nobody accepted (such as REVIEW) is refused.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="48" />
            <source>The REVIEW layer after the operator's edits: markers ticked 'accept' are exported (for raw frames with their pixel_x / pixel_y as corrected).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="52" />
            <source>Prefix of the file names when OUTPUT is a folder.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="56" />
            <source>Format</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="57" />
            <source>The photogrammetry engine to write for: odm (OpenDroneMap gcp_list.txt), metashape (Agisoft Metashape reference + marker projections), pix4d (Pix4D GCPs + image marks) or points (QGIS Georeferencer .points).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="61" />
            <source>Output file, or folder for two-file formats</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="62" />
            <source>The file to write (ODM, .points); Metashape and Pix4D write two files into this folder.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="63" />
            <source>Export audit log</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="64" />
            <source>JSON files (*.json)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="65" />
            <source>What was exported, from which decisions, with the files' SHA-256.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="75" />
            <source>VALIDATED and REVIEW come from different runs: one is a raw-frames layer, the other an orthophoto layer; give the two layers of one run</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="83" />
            <source>no marker to export: {label} holds no validated marker and no REVIEW row is accepted</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/export_markers.py" line="108" />
            <source>{n} markers written as {fmt}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="358" />
            <source>Project id</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="487" />
            <source>Validated markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="489" />
            <source>Reviewed markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="498" />
            <source>{label} is given as VALIDATED and as REVIEW; give each layer once</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>GcpDetect</name>
        <message>
            <location filename="../plugin.py" line="64" />
            <source>Review GCP markers</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../plugin.py" line="67" />
            <source>Review GCP markers: step through a REVIEW layer, accept, reject, move</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../plugin.py" line="70" />
            <location filename="../plugin.py" line="102" />
            <source>&amp;GCP Detect</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="90" />
            <source>GCP Detect needs OpenCV in QGIS's Python. Debian/Ubuntu: apt install python3-opencv; Windows (OSGeo4W shell) or macOS: {command} (pinned to keep the numpy QGIS was built with)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="126" />
            <source>{path}: output folder {folder} cannot be created ({error})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="150" />
            <source>an input raster layer could not be loaded</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="153" />
            <source>{name}: not a file-based raster (provider {provider}); save it as GeoTIFF first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="159" />
            <source>{path}: raster file not found</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="196" />
            <source>(the field reason of a review row)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="196" />
            <source>Review reasons</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="268" />
            <source>{name}: '{value}' is not one of {options}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="271" />
            <source>{name}: one value expected, got {value}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="314" />
            <source>Incorrect parameter value for {name}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="340" />
            <source>{key}: no layer given; choose the VALIDATED (or OBSERVATIONS) layer of a detection run</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="350" />
            <source>layer '{name}' ({key}, {path})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/base.py" line="351" />
            <source>layer '{name}' ({key})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="323" />
            <source>surveyed GCPs given twice: as a CSV (GCPS) and as a point layer (GCPS_LAYER); give one of the two</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="337" />
            <source>{label}: no GCP name field '{wanted}' (fields: {listing}); choose GCPS_NAME_FIELD</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="342" />
            <source>GCPS_CRS is ignored for a GCP layer: its own CRS is the survey's</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/params.py" line="346" />
            <source>{n} surveyed GCPs from {label} (names from '{field}', CRS {crs})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/provider.py" line="46" />
            <source>Models</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/provider.py" line="78" />
            <source>{name}: the model could not be read; not added</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/provider.py" line="104" />
            <source>GCP Detect</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/styles.py" line="27" />
            <source>style {qml} could not be applied: {message}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="62" />
            <location filename="../review/panel.py" line="346" />
            <source>No row</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="130" />
            <source>pixel {x:.2f}, {y:.2f}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="146" />
            <source>GCP review</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="167" />
            <source>Layer</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="174" />
            <source>Include validated rows</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="188" />
            <source>Residual</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="188" />
            <source>Score</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="188" />
            <source>Sigma</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="189" />
            <source>Moved</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="195" />
            <source>File</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="213" />
            <source>Previous row (Left)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="213" />
            <source>◀ Previous</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="214" />
            <source>Next row (Right)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="214" />
            <source>Next ▶</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="215" />
            <source>Next row without a decision (U)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="215" />
            <source>Undecided [U]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="221" />
            <source>Accept [A]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="221" />
            <source>Accept this marker as control: accept = true (A)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="222" />
            <source>Reject [R]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="222" />
            <source>Reject this marker: accept = false (R)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="223" />
            <source>Click the true centre on the chip or on the map (M; Esc cancels)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="223" />
            <source>Move [M]</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="225" />
            <source>Put the centre back where it was detected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="225" />
            <source>Reset</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="231" />
            <source>Note</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="233" />
            <source>why [N]; Enter writes it</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="237" />
            <source>Go to the next undecided row after a decision</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="334" />
            <source>no layer</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="335" />
            <source>Choose a REVIEW, VALIDATED or OBSERVATIONS layer of GCP Detect.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="337" />
            <source>No layer to review</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="344" />
            <source>{layer}: no row to review</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="345" />
            <source>Tick 'Include validated rows' to step through the validated markers.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="352" />
            <source>accepted</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="352" />
            <source>rejected</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="352" />
            <source>undecided</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="356" />
            <source>control</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="359" />
            <source>no GCP name</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="360" />
            <source>&lt;b&gt;{n} of {total}&lt;/b&gt; · &lt;b&gt;{name}&lt;/b&gt; · {status} · &lt;span style='color:{colour}'&gt;&lt;b&gt;{decision}&lt;/b&gt;&lt;/span&gt;</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="368" />
            <source>{was} → {now} moved</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="373" />
            <source>predicted (pose)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="373" />
            <source>surveyed point</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="374" />
            <source>&lt;span style='color:#d7191c'&gt;✕ detected&lt;/span&gt; &amp;nbsp; &lt;span style='color:#2b83ba'&gt;○ {predicted}&lt;/span&gt; &amp;nbsp; &lt;span style='color:#1a9641'&gt;✛ moved&lt;/span&gt; &amp;nbsp; (chip {size} px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="383" />
            <source>No chip: {error}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="391" />
            <source>&lt;b&gt;Unsaved edits&lt;/b&gt; in {layer}: save the layer's edits (Layer ▸ Save Layer Edits) to keep them.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="438" />
            <source>Every row has a decision.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="478" />
            <source>This row has no position on the map.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="496" />
            <source>Click the true centre on the chip or on the map (Esc cancels).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/panel.py" line="498" />
            <source>Click the true centre on the chip (Esc cancels).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="16" />
            <source>Raster without georeference</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="17" />
            <source>The raster has no CRS or no geotransform, so the target has a pixel position only. Georeference the raster (or use its frames workflow) before this marker can be control.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="20" />
            <source>Target touches empty pixels</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="21" />
            <source>Part of the target lies on nodata or masked pixels (the edge of the mosaic, a hole). Accept only if the visible part shows the centre clearly.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="24" />
            <source>Outside the CRS's area of use</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="25" />
            <source>The marker lies outside the area the target CRS is defined for; its coordinates may be distorted. Check the CRS of the run.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="28" />
            <source>Outside the area of interest</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="29" />
            <source>The marker lies outside the area of interest given to the run. Accept it only if the area was drawn too tight.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="32" />
            <source>Weak or uncertain match</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="33" />
            <source>The image matches the target only weakly, or the centre is uncertain or lopsided. Look at the chip: is it a target, and is the cross on its centre?</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="36" />
            <source>Could be another target type</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="37" />
            <source>Another target type fits this place almost as well. Check that it is a control target and that the centre is right.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="40" />
            <source>Second hit on one target</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="41" />
            <source>Another detection of the same target in the same image is the better one. Usually reject this one.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="44" />
            <source>No surveyed point nearby</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="45" />
            <source>No surveyed GCP lies within the match radius (or the code names no surveyed point). A target that was not surveyed, or a look-alike: usually reject.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="48" />
            <source>Code names a distant GCP</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="49" />
            <source>The coded target's ID names a surveyed point farther away than the match radius. Check the code and the survey.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="52" />
            <source>Identity uncertain</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="53" />
            <source>Another detection or surveyed point is almost as close (frames without pose: another layout of the survey fits almost as well), so which GCP this is is uncertain. Check the GCP name (the candidates are listed) before accepting.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="57" />
            <source>Too far from its surveyed point</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="58" />
            <source>The detected centre is farther from its surveyed point than the residual budget allows. Check the centre on the chip (move it if needed), then the survey.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="61" />
            <source>Disagrees with the frame's other GCPs</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="62" />
            <source>This observation does not fit the shift the frame's other observations agree on. Check that the right target was found in this frame.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="65" />
            <source>Looks different in other frames</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="66" />
            <source>The target's size or orientation on the ground differs from its other frames: perhaps another object. Compare with the chips of the same GCP.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="69" />
            <source>Target not predicted here</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="70" />
            <source>A target was found in this frame where no surveyed GCP is predicted. Name it (gcp_name and its survey) and accept, or reject it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="73" />
            <source>Seen once, nothing to check it</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="74" />
            <source>The only observation of this GCP in any frame, and alone in its frame: nothing confirms it. Accept only if the chip clearly shows the right target.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="77" />
            <source>Too few targets to name it</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="78" />
            <source>This frame has no pose, and it and the frames it overlaps show too few targets (or targets in a line) to tell which GCP this is by their layout. Name it from the candidates (or by eye), then accept.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="82" />
            <source>Frame overlaps no other frame</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="83" />
            <source>This frame has no pose, shows fewer than three targets and shares no ground with the other frames, so nothing names them. Name the target by eye (gcp_name and its survey) and accept, or reject it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/reasons.py" line="92" />
            <source>Validated</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="71" />
            <source>not a vector layer</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="76" />
            <source>{layer}: not a GCP Detect marker layer (no field {fields})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="253" />
            <source>{done} of {total} reviewed ({a} accepted, {r} rejected)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="293" />
            <source>{path}: the raster has no georeference</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="295" />
            <source>{layer}: the layer has no CRS</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="370" />
            <source>{layer}: the layer cannot be edited (its format is read-only); save it as a GeoPackage first</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="381" />
            <source>{layer}: the change was refused by the layer</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="391" />
            <source>row {n}</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="396" />
            <location filename="../review/session.py" line="468" />
            <source>no row to review</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="403" />
            <source>{name} is validated: it is control whatever accept says. To leave it out of the export, delete the row from the layer</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="408" />
            <source>{name}: accepted (accept = true)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="412" />
            <source>{name}: rejected (accept = false)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="416" />
            <source>{name}: decision cleared (accept = null)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="425" />
            <source>{name}: note written</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="434" />
            <source>not a pixel position</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="435" />
            <source>{name}: centre moved to pixel ({x:.2f}, {y:.2f})</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="446" />
            <source>a raw-frames row is moved on its chip: the map shows only where the raw pose puts it</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="459" />
            <source>this row has no detected position</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../review/session.py" line="471" />
            <source>this row has no file or pixel position</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>MakeTargetAlgorithm</name>
        <message>
            <location filename="../processing/make_target.py" line="57" />
            <source>Make target image</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="58" />
            <source>Targets</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="63" />
            <source>Renders one of the built-in GCP targets as an 8-bit grey image: to print and lay out in the field, or to use as the TEMPLATE of Detect GCP targets. The target centre is the image centre.&lt;br&gt;&lt;br&gt;Size it in pixels (SIZE_PX, MARGIN_PX), or as printed: PRINT_SIZE and PRINT_MARGIN in PRINT_UNIT (mm, cm, in) at DPI dots per inch give the pixels (e.g. 600 mm at 300 DPI: 7087 px). The DPI is written into the PNG (pHYs) or TIFF (resolution tags), so the image prints at its size.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="73" />
            <source>Target type</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="74" />
            <source>Which built-in target to draw: checkerboard (2x2, dark top-left), checkerboard_border (inside a light border), cross_square (black square, white cross), cross (white cross on dark ground), ring (bull's-eye).</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="78" />
            <source>Target side (px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="80" />
            <source>Side of the target in pixels; a print size below wins over it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="83" />
            <source>Light margin (px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="85" />
            <source>Light margin drawn around the target on every side; a print margin below wins over it.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="88" />
            <source>Printed target side</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="90" />
            <source>Side of the target as printed, in the print unit; with the DPI it gives the side in pixels.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="93" />
            <source>Printed light margin</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="95" />
            <source>Light margin as printed, in the print unit, on every side.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="97" />
            <source>Print unit</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="98" />
            <source>Unit of the print size and margin: mm, cm or in.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="100" />
            <source>Print resolution (DPI)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="102" />
            <source>Dots per inch of the print: turns the print size into pixels, and is written into the image.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="105" />
            <source>Target image</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="106" />
            <source>PNG (*.png);;TIFF (*.tif *.tiff)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="107" />
            <source>The image file to write (PNG or TIFF); its folder is created when missing.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="109" />
            <source>Target side written (px)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="122" />
            <source>PRINT_SIZE at {dpi:g} DPI is {size} px; choose a size or DPI giving 8 to 20000 px</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="140" />
            <source>{path}: the image could not be encoded</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/make_target.py" line="146" />
            <source>{kind}, {size} px ({printed:.1f} {unit} at {dpi:g} DPI), written to {path}</source>
            <translation type="unfinished" />
        </message>
    </context>
    <context>
        <name>VerifyRunAlgorithm</name>
        <message>
            <location filename="../processing/verify_run.py" line="20" />
            <source>Verify detection run</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="21" />
            <source>Quality control</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="23" />
            <source>Reads the audit JSON of a detection run and fails when the log is missing, holds no detection, exports a marker that is not validated, exports a residual over the budget, mixes target CRSs, or when an export it lists is missing or was changed after the run.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="31" />
            <source>Audit log</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="32" />
            <source>The audit JSON written by Detect GCP targets.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="35" />
            <source>Residual budget (m)</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="38" />
            <source>Largest residual, in metres, an exported marker may have. Unknown residuals (no survey) pass.</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="40" />
            <source>Summary</source>
            <translation type="unfinished" />
        </message>
        <message>
            <location filename="../processing/verify_run.py" line="48" />
            <source>Verification failed: {reason}</source>
            <translation type="unfinished" />
        </message>
    </context>
</TS>
