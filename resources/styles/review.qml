<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>
<qgis simplifyDrawingTol="1" simplifyAlgorithm="0" simplifyMaxScale="1" maxScale="0" minScale="100000000" simplifyLocal="1" hasScaleBasedVisibilityFlag="0" readOnly="0" styleCategories="AllStyleCategories" version="3.22.16-Białowieża" symbologyReferenceScale="-1" simplifyDrawingHints="1" labelsEnabled="1">
  <flags>
    <Identifiable>1</Identifiable>
    <Removable>1</Removable>
    <Searchable>1</Searchable>
    <Private>0</Private>
  </flags>
  <temporal limitMode="0" endField="" startField="" mode="0" accumulate="0" endExpression="" durationField="" durationUnit="min" startExpression="" fixedDuration="0" enabled="0">
    <fixedRange>
      <start></start>
      <end></end>
    </fixedRange>
  </temporal>
  <renderer-v2 enableorderby="0" referencescale="-1" forceraster="0" symbollevels="0" type="singleSymbol">
    <symbols>
      <symbol alpha="1" force_rhr="0" name="0" clip_to_extent="1" type="marker">
        <data_defined_properties>
          <Option type="Map">
            <Option value="" name="name" type="QString"/>
            <Option name="properties"/>
            <Option value="collection" name="type" type="QString"/>
          </Option>
        </data_defined_properties>
        <layer class="SimpleMarker" locked="0" pass="0" enabled="1">
          <Option type="Map">
            <Option value="0" name="angle" type="QString"/>
            <Option value="square" name="cap_style" type="QString"/>
            <Option value="0,0,0,0" name="color" type="QString"/>
            <Option value="1" name="horizontal_anchor_point" type="QString"/>
            <Option value="bevel" name="joinstyle" type="QString"/>
            <Option value="circle" name="name" type="QString"/>
            <Option value="0,0" name="offset" type="QString"/>
            <Option value="3x:0,0,0,0,0,0" name="offset_map_unit_scale" type="QString"/>
            <Option value="MM" name="offset_unit" type="QString"/>
            <Option value="215,25,28,255" name="outline_color" type="QString"/>
            <Option value="solid" name="outline_style" type="QString"/>
            <Option value="0.6" name="outline_width" type="QString"/>
            <Option value="3x:0,0,0,0,0,0" name="outline_width_map_unit_scale" type="QString"/>
            <Option value="MM" name="outline_width_unit" type="QString"/>
            <Option value="diameter" name="scale_method" type="QString"/>
            <Option value="4" name="size" type="QString"/>
            <Option value="3x:0,0,0,0,0,0" name="size_map_unit_scale" type="QString"/>
            <Option value="MM" name="size_unit" type="QString"/>
            <Option value="1" name="vertical_anchor_point" type="QString"/>
          </Option>
          <prop k="angle" v="0"/>
          <prop k="cap_style" v="square"/>
          <prop k="color" v="0,0,0,0"/>
          <prop k="horizontal_anchor_point" v="1"/>
          <prop k="joinstyle" v="bevel"/>
          <prop k="name" v="circle"/>
          <prop k="offset" v="0,0"/>
          <prop k="offset_map_unit_scale" v="3x:0,0,0,0,0,0"/>
          <prop k="offset_unit" v="MM"/>
          <prop k="outline_color" v="215,25,28,255"/>
          <prop k="outline_style" v="solid"/>
          <prop k="outline_width" v="0.6"/>
          <prop k="outline_width_map_unit_scale" v="3x:0,0,0,0,0,0"/>
          <prop k="outline_width_unit" v="MM"/>
          <prop k="scale_method" v="diameter"/>
          <prop k="size" v="4"/>
          <prop k="size_map_unit_scale" v="3x:0,0,0,0,0,0"/>
          <prop k="size_unit" v="MM"/>
          <prop k="vertical_anchor_point" v="1"/>
          <data_defined_properties>
            <Option type="Map">
              <Option value="" name="name" type="QString"/>
              <Option name="properties"/>
              <Option value="collection" name="type" type="QString"/>
            </Option>
          </data_defined_properties>
        </layer>
        <layer class="SimpleMarker" locked="0" pass="0" enabled="1">
          <Option type="Map">
            <Option value="0" name="angle" type="QString"/>
            <Option value="square" name="cap_style" type="QString"/>
            <Option value="215,25,28,255" name="color" type="QString"/>
            <Option value="1" name="horizontal_anchor_point" type="QString"/>
            <Option value="bevel" name="joinstyle" type="QString"/>
            <Option value="cross" name="name" type="QString"/>
            <Option value="0,0" name="offset" type="QString"/>
            <Option value="3x:0,0,0,0,0,0" name="offset_map_unit_scale" type="QString"/>
            <Option value="MM" name="offset_unit" type="QString"/>
            <Option value="215,25,28,255" name="outline_color" type="QString"/>
            <Option value="solid" name="outline_style" type="QString"/>
            <Option value="0.4" name="outline_width" type="QString"/>
            <Option value="3x:0,0,0,0,0,0" name="outline_width_map_unit_scale" type="QString"/>
            <Option value="MM" name="outline_width_unit" type="QString"/>
            <Option value="diameter" name="scale_method" type="QString"/>
            <Option value="6" name="size" type="QString"/>
            <Option value="3x:0,0,0,0,0,0" name="size_map_unit_scale" type="QString"/>
            <Option value="MM" name="size_unit" type="QString"/>
            <Option value="1" name="vertical_anchor_point" type="QString"/>
          </Option>
          <prop k="angle" v="0"/>
          <prop k="cap_style" v="square"/>
          <prop k="color" v="215,25,28,255"/>
          <prop k="horizontal_anchor_point" v="1"/>
          <prop k="joinstyle" v="bevel"/>
          <prop k="name" v="cross"/>
          <prop k="offset" v="0,0"/>
          <prop k="offset_map_unit_scale" v="3x:0,0,0,0,0,0"/>
          <prop k="offset_unit" v="MM"/>
          <prop k="outline_color" v="215,25,28,255"/>
          <prop k="outline_style" v="solid"/>
          <prop k="outline_width" v="0.4"/>
          <prop k="outline_width_map_unit_scale" v="3x:0,0,0,0,0,0"/>
          <prop k="outline_width_unit" v="MM"/>
          <prop k="scale_method" v="diameter"/>
          <prop k="size" v="6"/>
          <prop k="size_map_unit_scale" v="3x:0,0,0,0,0,0"/>
          <prop k="size_unit" v="MM"/>
          <prop k="vertical_anchor_point" v="1"/>
          <data_defined_properties>
            <Option type="Map">
              <Option value="" name="name" type="QString"/>
              <Option name="properties"/>
              <Option value="collection" name="type" type="QString"/>
            </Option>
          </data_defined_properties>
        </layer>
      </symbol>
    </symbols>
    <rotation/>
    <sizescale/>
  </renderer-v2>
  <labeling type="simple">
    <settings calloutType="simple">
      <text-style fontWeight="50" fontLetterSpacing="0" fontWordSpacing="0" allowHtml="0" useSubstitutions="0" fontSize="9" blendMode="0" legendString="Aa" fontStrikeout="0" textColor="215,25,28,255" fontSizeUnit="Point" fontFamily="DejaVu LGC Sans" textOrientation="horizontal" fontSizeMapUnitScale="3x:0,0,0,0,0,0" capitalization="0" fontUnderline="0" previewBkgrdColor="255,255,255,255" fontKerning="1" multilineHeight="1" isExpression="1" textOpacity="1" fontItalic="0" namedStyle="" fieldName="coalesce(&quot;gcp_name&quot; || ': ', '') || represent_value(&quot;reason&quot;)">
        <families/>
        <text-buffer bufferColor="255,255,255,255" bufferSize="0.80000000000000004" bufferSizeUnits="MM" bufferBlendMode="0" bufferOpacity="1" bufferJoinStyle="128" bufferSizeMapUnitScale="3x:0,0,0,0,0,0" bufferDraw="1" bufferNoFill="1"/>
        <text-mask maskType="0" maskEnabled="0" maskSizeUnits="MM" maskedSymbolLayers="" maskSizeMapUnitScale="3x:0,0,0,0,0,0" maskOpacity="1" maskSize="1.5" maskJoinStyle="128"/>
        <background shapeRadiiUnit="MM" shapeRadiiY="0" shapeRotation="0" shapeFillColor="255,255,255,255" shapeOffsetX="0" shapeBorderWidthUnit="MM" shapeRadiiX="0" shapeRotationType="0" shapeDraw="0" shapeSizeType="0" shapeBlendMode="0" shapeOffsetY="0" shapeBorderWidthMapUnitScale="3x:0,0,0,0,0,0" shapeOffsetMapUnitScale="3x:0,0,0,0,0,0" shapeSVGFile="" shapeRadiiMapUnitScale="3x:0,0,0,0,0,0" shapeSizeX="0" shapeBorderWidth="0" shapeJoinStyle="64" shapeSizeMapUnitScale="3x:0,0,0,0,0,0" shapeType="0" shapeSizeY="0" shapeBorderColor="128,128,128,255" shapeSizeUnit="MM" shapeOffsetUnit="MM" shapeOpacity="1">
          <symbol alpha="1" force_rhr="0" name="fillSymbol" clip_to_extent="1" type="fill">
            <data_defined_properties>
              <Option type="Map">
                <Option value="" name="name" type="QString"/>
                <Option name="properties"/>
                <Option value="collection" name="type" type="QString"/>
              </Option>
            </data_defined_properties>
            <layer class="SimpleFill" locked="0" pass="0" enabled="1">
              <Option type="Map">
                <Option value="3x:0,0,0,0,0,0" name="border_width_map_unit_scale" type="QString"/>
                <Option value="255,255,255,255" name="color" type="QString"/>
                <Option value="bevel" name="joinstyle" type="QString"/>
                <Option value="0,0" name="offset" type="QString"/>
                <Option value="3x:0,0,0,0,0,0" name="offset_map_unit_scale" type="QString"/>
                <Option value="MM" name="offset_unit" type="QString"/>
                <Option value="128,128,128,255" name="outline_color" type="QString"/>
                <Option value="no" name="outline_style" type="QString"/>
                <Option value="0" name="outline_width" type="QString"/>
                <Option value="MM" name="outline_width_unit" type="QString"/>
                <Option value="solid" name="style" type="QString"/>
              </Option>
              <prop k="border_width_map_unit_scale" v="3x:0,0,0,0,0,0"/>
              <prop k="color" v="255,255,255,255"/>
              <prop k="joinstyle" v="bevel"/>
              <prop k="offset" v="0,0"/>
              <prop k="offset_map_unit_scale" v="3x:0,0,0,0,0,0"/>
              <prop k="offset_unit" v="MM"/>
              <prop k="outline_color" v="128,128,128,255"/>
              <prop k="outline_style" v="no"/>
              <prop k="outline_width" v="0"/>
              <prop k="outline_width_unit" v="MM"/>
              <prop k="style" v="solid"/>
              <data_defined_properties>
                <Option type="Map">
                  <Option value="" name="name" type="QString"/>
                  <Option name="properties"/>
                  <Option value="collection" name="type" type="QString"/>
                </Option>
              </data_defined_properties>
            </layer>
          </symbol>
        </background>
        <shadow shadowRadius="1.5" shadowOffsetGlobal="1" shadowOffsetUnit="MM" shadowRadiusUnit="MM" shadowOffsetAngle="135" shadowColor="0,0,0,255" shadowUnder="0" shadowRadiusMapUnitScale="3x:0,0,0,0,0,0" shadowOpacity="0.69999999999999996" shadowRadiusAlphaOnly="0" shadowScale="100" shadowBlendMode="6" shadowOffsetDist="1" shadowDraw="0" shadowOffsetMapUnitScale="3x:0,0,0,0,0,0"/>
        <dd_properties>
          <Option type="Map">
            <Option value="" name="name" type="QString"/>
            <Option name="properties"/>
            <Option value="collection" name="type" type="QString"/>
          </Option>
        </dd_properties>
        <substitutions/>
      </text-style>
      <text-format autoWrapLength="0" reverseDirectionSymbol="0" multilineAlign="3" leftDirectionSymbol="&lt;" rightDirectionSymbol=">" decimals="3" wrapChar="" useMaxLineLengthForAutoWrap="1" addDirectionSymbol="0" formatNumbers="0" placeDirectionSymbol="0" plussign="0"/>
      <placement dist="0" predefinedPositionOrder="TR,TL,BR,BL,R,L,TSR,BSR" centroidInside="0" overrunDistanceUnit="MM" geometryGeneratorEnabled="0" polygonPlacementFlags="2" fitInPolygonOnly="0" repeatDistanceUnits="MM" overrunDistance="0" layerType="UnknownGeometry" labelOffsetMapUnitScale="3x:0,0,0,0,0,0" priority="5" offsetType="0" maxCurvedCharAngleIn="25" preserveRotation="1" quadOffset="4" overrunDistanceMapUnitScale="3x:0,0,0,0,0,0" geometryGenerator="" distUnits="MM" geometryGeneratorType="PointGeometry" xOffset="0" lineAnchorPercent="0.5" yOffset="0" maxCurvedCharAngleOut="-25" centroidWhole="0" repeatDistanceMapUnitScale="3x:0,0,0,0,0,0" lineAnchorClipping="0" placement="0" rotationAngle="0" rotationUnit="AngleDegrees" lineAnchorType="0" placementFlags="10" distMapUnitScale="3x:0,0,0,0,0,0" offsetUnits="MM" repeatDistance="0"/>
      <rendering displayAll="0" scaleVisibility="0" upsidedownLabels="0" fontMaxPixelSize="10000" mergeLines="0" scaleMin="0" minFeatureSize="0" obstacle="1" zIndex="0" unplacedVisibility="0" maxNumLabels="2000" obstacleType="1" fontMinPixelSize="0" drawLabels="1" labelPerPart="0" fontLimitPixelSize="0" obstacleFactor="1" scaleMax="0" limitNumLabels="0"/>
      <dd_properties>
        <Option type="Map">
          <Option value="" name="name" type="QString"/>
          <Option name="properties"/>
          <Option value="collection" name="type" type="QString"/>
        </Option>
      </dd_properties>
      <callout type="simple">
        <Option type="Map">
          <Option value="pole_of_inaccessibility" name="anchorPoint" type="QString"/>
          <Option value="0" name="blendMode" type="int"/>
          <Option name="ddProperties" type="Map">
            <Option value="" name="name" type="QString"/>
            <Option name="properties"/>
            <Option value="collection" name="type" type="QString"/>
          </Option>
          <Option value="false" name="drawToAllParts" type="bool"/>
          <Option value="0" name="enabled" type="QString"/>
          <Option value="point_on_exterior" name="labelAnchorPoint" type="QString"/>
          <Option value="&lt;symbol alpha=&quot;1&quot; force_rhr=&quot;0&quot; name=&quot;symbol&quot; clip_to_extent=&quot;1&quot; type=&quot;line&quot;>&lt;data_defined_properties>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;&quot; name=&quot;name&quot; type=&quot;QString&quot;/>&lt;Option name=&quot;properties&quot;/>&lt;Option value=&quot;collection&quot; name=&quot;type&quot; type=&quot;QString&quot;/>&lt;/Option>&lt;/data_defined_properties>&lt;layer class=&quot;SimpleLine&quot; locked=&quot;0&quot; pass=&quot;0&quot; enabled=&quot;1&quot;>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;0&quot; name=&quot;align_dash_pattern&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;square&quot; name=&quot;capstyle&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;5;2&quot; name=&quot;customdash&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; name=&quot;customdash_map_unit_scale&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;MM&quot; name=&quot;customdash_unit&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;0&quot; name=&quot;dash_pattern_offset&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; name=&quot;dash_pattern_offset_map_unit_scale&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;MM&quot; name=&quot;dash_pattern_offset_unit&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;0&quot; name=&quot;draw_inside_polygon&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;bevel&quot; name=&quot;joinstyle&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;60,60,60,255&quot; name=&quot;line_color&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;solid&quot; name=&quot;line_style&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;0.3&quot; name=&quot;line_width&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;MM&quot; name=&quot;line_width_unit&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;0&quot; name=&quot;offset&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; name=&quot;offset_map_unit_scale&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;MM&quot; name=&quot;offset_unit&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;0&quot; name=&quot;ring_filter&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;0&quot; name=&quot;trim_distance_end&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; name=&quot;trim_distance_end_map_unit_scale&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;MM&quot; name=&quot;trim_distance_end_unit&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;0&quot; name=&quot;trim_distance_start&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; name=&quot;trim_distance_start_map_unit_scale&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;MM&quot; name=&quot;trim_distance_start_unit&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;0&quot; name=&quot;tweak_dash_pattern_on_corners&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;0&quot; name=&quot;use_custom_dash&quot; type=&quot;QString&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; name=&quot;width_map_unit_scale&quot; type=&quot;QString&quot;/>&lt;/Option>&lt;prop k=&quot;align_dash_pattern&quot; v=&quot;0&quot;/>&lt;prop k=&quot;capstyle&quot; v=&quot;square&quot;/>&lt;prop k=&quot;customdash&quot; v=&quot;5;2&quot;/>&lt;prop k=&quot;customdash_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;prop k=&quot;customdash_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;dash_pattern_offset&quot; v=&quot;0&quot;/>&lt;prop k=&quot;dash_pattern_offset_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;prop k=&quot;dash_pattern_offset_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;draw_inside_polygon&quot; v=&quot;0&quot;/>&lt;prop k=&quot;joinstyle&quot; v=&quot;bevel&quot;/>&lt;prop k=&quot;line_color&quot; v=&quot;60,60,60,255&quot;/>&lt;prop k=&quot;line_style&quot; v=&quot;solid&quot;/>&lt;prop k=&quot;line_width&quot; v=&quot;0.3&quot;/>&lt;prop k=&quot;line_width_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;offset&quot; v=&quot;0&quot;/>&lt;prop k=&quot;offset_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;prop k=&quot;offset_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;ring_filter&quot; v=&quot;0&quot;/>&lt;prop k=&quot;trim_distance_end&quot; v=&quot;0&quot;/>&lt;prop k=&quot;trim_distance_end_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;prop k=&quot;trim_distance_end_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;trim_distance_start&quot; v=&quot;0&quot;/>&lt;prop k=&quot;trim_distance_start_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;prop k=&quot;trim_distance_start_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;tweak_dash_pattern_on_corners&quot; v=&quot;0&quot;/>&lt;prop k=&quot;use_custom_dash&quot; v=&quot;0&quot;/>&lt;prop k=&quot;width_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;data_defined_properties>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;&quot; name=&quot;name&quot; type=&quot;QString&quot;/>&lt;Option name=&quot;properties&quot;/>&lt;Option value=&quot;collection&quot; name=&quot;type&quot; type=&quot;QString&quot;/>&lt;/Option>&lt;/data_defined_properties>&lt;/layer>&lt;/symbol>" name="lineSymbol" type="QString"/>
          <Option value="0" name="minLength" type="double"/>
          <Option value="3x:0,0,0,0,0,0" name="minLengthMapUnitScale" type="QString"/>
          <Option value="MM" name="minLengthUnit" type="QString"/>
          <Option value="0" name="offsetFromAnchor" type="double"/>
          <Option value="3x:0,0,0,0,0,0" name="offsetFromAnchorMapUnitScale" type="QString"/>
          <Option value="MM" name="offsetFromAnchorUnit" type="QString"/>
          <Option value="0" name="offsetFromLabel" type="double"/>
          <Option value="3x:0,0,0,0,0,0" name="offsetFromLabelMapUnitScale" type="QString"/>
          <Option value="MM" name="offsetFromLabelUnit" type="QString"/>
        </Option>
      </callout>
    </settings>
  </labeling>
  <customproperties>
    <Option/>
  </customproperties>
  <blendMode>0</blendMode>
  <featureBlendMode>0</featureBlendMode>
  <layerOpacity>1</layerOpacity>
  <geometryOptions removeDuplicateNodes="0" geometryPrecision="0">
    <activeChecks type="StringList">
      <Option value="" type="QString"/>
    </activeChecks>
    <checkConfiguration/>
  </geometryOptions>
  <legend showLabelLegend="0" type="default-vector"/>
  <referencedLayers/>
  <fieldConfiguration>
    <field name="file" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="pixel_x" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="2" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="pixel_y" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="2" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="projected_x" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="3" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="projected_y" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="3" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="lon" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="7" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="lat" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="7" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="score" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="3" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="scale" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="3" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="angle_deg" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="1" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="sigma_px" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="3" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="template" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="source_crs" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="target_crs" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="gcp_name" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="survey_x" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="3" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="survey_y" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="3" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="survey_z" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="3" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="residual_m" configurationFlags="None">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" name="AllowNull" type="bool"/>
            <Option value="1e+15" name="Max" type="double"/>
            <Option value="-1e+15" name="Min" type="double"/>
            <Option value="3" name="Precision" type="int"/>
            <Option value="1" name="Step" type="double"/>
            <Option value="SpinBox" name="Style" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="status" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="reason" configurationFlags="None">
      <editWidget type="ValueMap">
        <config>
          <Option type="Map">
            <Option name="map" type="List">
              <Option type="Map">
                <Option value="no_georeference" name="Raster without georeference" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="nodata" name="Target touches empty pixels" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="out_of_crs_area" name="Outside the CRS's area of use" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="outside_aoi" name="Outside the area of interest" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="low_confidence" name="Weak or uncertain match" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="ambiguous" name="Could be another target type" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="duplicate" name="Second hit on one target" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="unmatched_detection" name="No surveyed point nearby" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="code_far_from_survey" name="Code names a distant GCP" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="ambiguous_match" name="Identity uncertain" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="residual_exceeds_budget" name="Too far from its surveyed point" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="frame_fit_outlier" name="Disagrees with the frame's other GCPs" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="inconsistent_across_frames" name="Looks different in other frames" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="unassigned_detection" name="Target not predicted here" type="QString"/>
              </Option>
              <Option type="Map">
                <Option value="unconfirmed_observation" name="Seen once, nothing to check it" type="QString"/>
              </Option>
            </Option>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="accept" configurationFlags="None">
      <editWidget type="CheckBox">
        <config>
          <Option type="Map">
            <Option value="" name="CheckedState" type="QString"/>
            <Option value="0" name="TextDisplayMethod" type="int"/>
            <Option value="" name="UncheckedState" type="QString"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="note" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
  </fieldConfiguration>
  <aliases>
    <alias name="Raster" index="0" field="file"/>
    <alias name="Pixel x" index="1" field="pixel_x"/>
    <alias name="Pixel y" index="2" field="pixel_y"/>
    <alias name="Easting" index="3" field="projected_x"/>
    <alias name="Northing" index="4" field="projected_y"/>
    <alias name="Longitude" index="5" field="lon"/>
    <alias name="Latitude" index="6" field="lat"/>
    <alias name="Score" index="7" field="score"/>
    <alias name="Scale" index="8" field="scale"/>
    <alias name="Angle (°)" index="9" field="angle_deg"/>
    <alias name="Sigma (px)" index="10" field="sigma_px"/>
    <alias name="Template" index="11" field="template"/>
    <alias name="Raster CRS" index="12" field="source_crs"/>
    <alias name="Target CRS" index="13" field="target_crs"/>
    <alias name="GCP" index="14" field="gcp_name"/>
    <alias name="Surveyed x" index="15" field="survey_x"/>
    <alias name="Surveyed y" index="16" field="survey_y"/>
    <alias name="Surveyed height" index="17" field="survey_z"/>
    <alias name="Residual (m)" index="18" field="residual_m"/>
    <alias name="Status" index="19" field="status"/>
    <alias name="Reason" index="20" field="reason"/>
    <alias name="Accept as control" index="21" field="accept"/>
    <alias name="Note" index="22" field="note"/>
  </aliases>
  <defaults>
    <default applyOnUpdate="0" expression="" field="file"/>
    <default applyOnUpdate="0" expression="" field="pixel_x"/>
    <default applyOnUpdate="0" expression="" field="pixel_y"/>
    <default applyOnUpdate="0" expression="" field="projected_x"/>
    <default applyOnUpdate="0" expression="" field="projected_y"/>
    <default applyOnUpdate="0" expression="" field="lon"/>
    <default applyOnUpdate="0" expression="" field="lat"/>
    <default applyOnUpdate="0" expression="" field="score"/>
    <default applyOnUpdate="0" expression="" field="scale"/>
    <default applyOnUpdate="0" expression="" field="angle_deg"/>
    <default applyOnUpdate="0" expression="" field="sigma_px"/>
    <default applyOnUpdate="0" expression="" field="template"/>
    <default applyOnUpdate="0" expression="" field="source_crs"/>
    <default applyOnUpdate="0" expression="" field="target_crs"/>
    <default applyOnUpdate="0" expression="" field="gcp_name"/>
    <default applyOnUpdate="0" expression="" field="survey_x"/>
    <default applyOnUpdate="0" expression="" field="survey_y"/>
    <default applyOnUpdate="0" expression="" field="survey_z"/>
    <default applyOnUpdate="0" expression="" field="residual_m"/>
    <default applyOnUpdate="0" expression="" field="status"/>
    <default applyOnUpdate="0" expression="" field="reason"/>
    <default applyOnUpdate="0" expression="" field="accept"/>
    <default applyOnUpdate="0" expression="" field="note"/>
  </defaults>
  <constraints>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="file" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="pixel_x" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="pixel_y" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="projected_x" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="projected_y" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="lon" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="lat" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="score" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="scale" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="angle_deg" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="sigma_px" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="template" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="source_crs" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="target_crs" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="gcp_name" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="survey_x" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="survey_y" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="survey_z" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="residual_m" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="status" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="reason" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="accept" constraints="0"/>
    <constraint notnull_strength="0" unique_strength="0" exp_strength="0" field="note" constraints="0"/>
  </constraints>
  <constraintExpressions>
    <constraint exp="" desc="" field="file"/>
    <constraint exp="" desc="" field="pixel_x"/>
    <constraint exp="" desc="" field="pixel_y"/>
    <constraint exp="" desc="" field="projected_x"/>
    <constraint exp="" desc="" field="projected_y"/>
    <constraint exp="" desc="" field="lon"/>
    <constraint exp="" desc="" field="lat"/>
    <constraint exp="" desc="" field="score"/>
    <constraint exp="" desc="" field="scale"/>
    <constraint exp="" desc="" field="angle_deg"/>
    <constraint exp="" desc="" field="sigma_px"/>
    <constraint exp="" desc="" field="template"/>
    <constraint exp="" desc="" field="source_crs"/>
    <constraint exp="" desc="" field="target_crs"/>
    <constraint exp="" desc="" field="gcp_name"/>
    <constraint exp="" desc="" field="survey_x"/>
    <constraint exp="" desc="" field="survey_y"/>
    <constraint exp="" desc="" field="survey_z"/>
    <constraint exp="" desc="" field="residual_m"/>
    <constraint exp="" desc="" field="status"/>
    <constraint exp="" desc="" field="reason"/>
    <constraint exp="" desc="" field="accept"/>
    <constraint exp="" desc="" field="note"/>
  </constraintExpressions>
  <expressionfields/>
  <attributeactions>
    <actionsetting isEnabledOnlyWhenEditable="0" capture="0" name="Review this marker in the GCP review panel" notificationMessage="" id="{6c0f8d0e-3b1a-4c52-9d55-0a1b2c3d4e01}" shortTitle="Review marker" icon="" action="from qgis.utils import iface, plugins&#xa;plugin = plugins.get(&quot;gcp_detect&quot;)&#xa;if plugin is None:&#xa;    iface.messageBar().pushWarning(&quot;GCP Detect&quot;, &quot;Enable the GCP Detect plugin to use its review panel&quot;)&#xa;else:&#xa;    plugin.open_review(&quot;[% @layer_id %]&quot;, [% $id %])&#xa;" type="1">
      <actionScope id="Feature"/>
      <actionScope id="Canvas"/>
    </actionsetting>
    <actionsetting isEnabledOnlyWhenEditable="0" capture="0" name="Open the GCP review panel on this layer" notificationMessage="" id="{6c0f8d0e-3b1a-4c52-9d55-0a1b2c3d4e02}" shortTitle="Review panel" icon="" action="from qgis.utils import iface, plugins&#xa;plugin = plugins.get(&quot;gcp_detect&quot;)&#xa;if plugin is None:&#xa;    iface.messageBar().pushWarning(&quot;GCP Detect&quot;, &quot;Enable the GCP Detect plugin to use its review panel&quot;)&#xa;else:&#xa;    plugin.open_review(&quot;[% @layer_id %]&quot;)&#xa;" type="1">
      <actionScope id="Layer"/>
    </actionsetting>
  </attributeactions>
  <attributetableconfig actionWidgetStyle="dropDown" sortExpression="" sortOrder="0">
    <columns>
      <column name="accept" width="-1" hidden="0" type="field"/>
      <column name="note" width="200" hidden="0" type="field"/>
      <column name="gcp_name" width="-1" hidden="0" type="field"/>
      <column name="status" width="-1" hidden="0" type="field"/>
      <column name="reason" width="240" hidden="0" type="field"/>
      <column name="score" width="-1" hidden="0" type="field"/>
      <column name="sigma_px" width="-1" hidden="0" type="field"/>
      <column name="residual_m" width="-1" hidden="0" type="field"/>
      <column name="file" width="200" hidden="0" type="field"/>
      <column name="pixel_x" width="-1" hidden="0" type="field"/>
      <column name="pixel_y" width="-1" hidden="0" type="field"/>
      <column name="projected_x" width="-1" hidden="0" type="field"/>
      <column name="projected_y" width="-1" hidden="0" type="field"/>
      <column name="lon" width="-1" hidden="0" type="field"/>
      <column name="lat" width="-1" hidden="0" type="field"/>
      <column name="scale" width="-1" hidden="0" type="field"/>
      <column name="angle_deg" width="-1" hidden="0" type="field"/>
      <column name="template" width="-1" hidden="0" type="field"/>
      <column name="source_crs" width="-1" hidden="0" type="field"/>
      <column name="target_crs" width="-1" hidden="0" type="field"/>
      <column name="survey_x" width="-1" hidden="0" type="field"/>
      <column name="survey_y" width="-1" hidden="0" type="field"/>
      <column name="survey_z" width="-1" hidden="0" type="field"/>
      <column width="-1" hidden="1" type="actions"/>
    </columns>
  </attributetableconfig>
  <conditionalstyles>
    <rowstyles/>
    <fieldstyles/>
  </conditionalstyles>
  <storedexpressions/>
  <editform tolerant="1"></editform>
  <editforminit/>
  <editforminitcodesource>0</editforminitcodesource>
  <editforminitfilepath></editforminitfilepath>
  <editforminitcode><![CDATA[]]></editforminitcode>
  <featformsuppress>0</featformsuppress>
  <editorlayout>tablayout</editorlayout>
  <attributeEditorForm>
    <attributeEditorContainer groupBox="1" columnCount="1" visibilityExpressionEnabled="0" name="Your decision" showLabel="1" visibilityExpression="">
      <attributeEditorField name="accept" index="21" showLabel="1"/>
      <attributeEditorField name="note" index="22" showLabel="1"/>
    </attributeEditorContainer>
    <attributeEditorContainer groupBox="1" columnCount="1" visibilityExpressionEnabled="0" name="Why it is here" showLabel="1" visibilityExpression="">
      <attributeEditorField name="status" index="19" showLabel="1"/>
      <attributeEditorField name="reason" index="20" showLabel="1"/>
      <attributeEditorField name="gcp_name" index="14" showLabel="1"/>
    </attributeEditorContainer>
    <attributeEditorContainer groupBox="1" columnCount="1" visibilityExpressionEnabled="0" name="Measurement" showLabel="1" visibilityExpression="">
      <attributeEditorField name="score" index="7" showLabel="1"/>
      <attributeEditorField name="sigma_px" index="10" showLabel="1"/>
      <attributeEditorField name="residual_m" index="18" showLabel="1"/>
      <attributeEditorField name="scale" index="8" showLabel="1"/>
      <attributeEditorField name="angle_deg" index="9" showLabel="1"/>
      <attributeEditorField name="template" index="11" showLabel="1"/>
    </attributeEditorContainer>
    <attributeEditorContainer groupBox="1" columnCount="1" visibilityExpressionEnabled="0" name="Position" showLabel="1" visibilityExpression="">
      <attributeEditorField name="file" index="0" showLabel="1"/>
      <attributeEditorField name="pixel_x" index="1" showLabel="1"/>
      <attributeEditorField name="pixel_y" index="2" showLabel="1"/>
      <attributeEditorField name="projected_x" index="3" showLabel="1"/>
      <attributeEditorField name="projected_y" index="4" showLabel="1"/>
      <attributeEditorField name="lon" index="5" showLabel="1"/>
      <attributeEditorField name="lat" index="6" showLabel="1"/>
      <attributeEditorField name="survey_x" index="15" showLabel="1"/>
      <attributeEditorField name="survey_y" index="16" showLabel="1"/>
      <attributeEditorField name="survey_z" index="17" showLabel="1"/>
      <attributeEditorField name="source_crs" index="12" showLabel="1"/>
      <attributeEditorField name="target_crs" index="13" showLabel="1"/>
    </attributeEditorContainer>
  </attributeEditorForm>
  <editable>
    <field name="accept" editable="1"/>
    <field name="angle_deg" editable="0"/>
    <field name="file" editable="0"/>
    <field name="gcp_name" editable="0"/>
    <field name="lat" editable="0"/>
    <field name="lon" editable="0"/>
    <field name="note" editable="1"/>
    <field name="pixel_x" editable="0"/>
    <field name="pixel_y" editable="0"/>
    <field name="projected_x" editable="0"/>
    <field name="projected_y" editable="0"/>
    <field name="reason" editable="0"/>
    <field name="residual_m" editable="0"/>
    <field name="scale" editable="0"/>
    <field name="score" editable="0"/>
    <field name="sigma_px" editable="0"/>
    <field name="source_crs" editable="0"/>
    <field name="status" editable="0"/>
    <field name="survey_x" editable="0"/>
    <field name="survey_y" editable="0"/>
    <field name="survey_z" editable="0"/>
    <field name="target_crs" editable="0"/>
    <field name="template" editable="0"/>
  </editable>
  <labelOnTop/>
  <reuseLastValue/>
  <dataDefinedFieldProperties/>
  <widgets/>
  <previewExpression>coalesce("gcp_name", 'row ' || $id)</previewExpression>
  <mapTip>&lt;b>[% coalesce("gcp_name", 'no GCP name') %]&lt;/b> · [% "status" %] · [% CASE WHEN "accept" IS NULL THEN 'undecided' WHEN "accept" THEN 'accepted' ELSE 'rejected' END %]&lt;br>&lt;b>[% represent_value("reason") %]&lt;/b>&lt;br>score [% format_number("score", 3) %] · sigma [% format_number("sigma_px", 3) %] px[% CASE WHEN "residual_m" IS NOT NULL THEN ' · residual ' || format_number("residual_m", 3) || ' m' END %][% CASE WHEN "note" IS NOT NULL THEN '&lt;br>&lt;i>' || "note" || '&lt;/i>' END %]</mapTip>
  <layerGeometryType>0</layerGeometryType>
</qgis>
