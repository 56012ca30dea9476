<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>
<qgis styleCategories="AllStyleCategories" hasScaleBasedVisibilityFlag="0" simplifyDrawingTol="1" symbologyReferenceScale="-1" maxScale="0" minScale="100000000" simplifyAlgorithm="0" version="3.22.16-Białowieża" simplifyDrawingHints="1" simplifyMaxScale="1" readOnly="0" labelsEnabled="1" simplifyLocal="1">
  <flags>
    <Identifiable>1</Identifiable>
    <Removable>1</Removable>
    <Searchable>1</Searchable>
    <Private>0</Private>
  </flags>
  <temporal endField="" durationUnit="min" startField="" accumulate="0" enabled="0" fixedDuration="0" durationField="" limitMode="0" endExpression="" mode="0" startExpression="">
    <fixedRange>
      <start></start>
      <end></end>
    </fixedRange>
  </temporal>
  <renderer-v2 forceraster="0" referencescale="-1" enableorderby="0" type="singleSymbol" symbollevels="0">
    <symbols>
      <symbol alpha="1" clip_to_extent="1" force_rhr="0" type="marker" name="0">
        <data_defined_properties>
          <Option type="Map">
            <Option value="" type="QString" name="name"/>
            <Option name="properties"/>
            <Option value="collection" type="QString" name="type"/>
          </Option>
        </data_defined_properties>
        <layer enabled="1" pass="0" locked="0" class="SimpleMarker">
          <Option type="Map">
            <Option value="0" type="QString" name="angle"/>
            <Option value="square" type="QString" name="cap_style"/>
            <Option value="0,0,0,0" type="QString" name="color"/>
            <Option value="1" type="QString" name="horizontal_anchor_point"/>
            <Option value="bevel" type="QString" name="joinstyle"/>
            <Option value="circle" type="QString" name="name"/>
            <Option value="0,0" type="QString" name="offset"/>
            <Option value="3x:0,0,0,0,0,0" type="QString" name="offset_map_unit_scale"/>
            <Option value="MM" type="QString" name="offset_unit"/>
            <Option value="26,150,65,255" type="QString" name="outline_color"/>
            <Option value="solid" type="QString" name="outline_style"/>
            <Option value="0.6" type="QString" name="outline_width"/>
            <Option value="3x:0,0,0,0,0,0" type="QString" name="outline_width_map_unit_scale"/>
            <Option value="MM" type="QString" name="outline_width_unit"/>
            <Option value="diameter" type="QString" name="scale_method"/>
            <Option value="4" type="QString" name="size"/>
            <Option value="3x:0,0,0,0,0,0" type="QString" name="size_map_unit_scale"/>
            <Option value="MM" type="QString" name="size_unit"/>
            <Option value="1" type="QString" name="vertical_anchor_point"/>
          </Option>
          <prop v="0" k="angle"/>
          <prop v="square" k="cap_style"/>
          <prop v="0,0,0,0" k="color"/>
          <prop v="1" k="horizontal_anchor_point"/>
          <prop v="bevel" k="joinstyle"/>
          <prop v="circle" k="name"/>
          <prop v="0,0" k="offset"/>
          <prop v="3x:0,0,0,0,0,0" k="offset_map_unit_scale"/>
          <prop v="MM" k="offset_unit"/>
          <prop v="26,150,65,255" k="outline_color"/>
          <prop v="solid" k="outline_style"/>
          <prop v="0.6" k="outline_width"/>
          <prop v="3x:0,0,0,0,0,0" k="outline_width_map_unit_scale"/>
          <prop v="MM" k="outline_width_unit"/>
          <prop v="diameter" k="scale_method"/>
          <prop v="4" k="size"/>
          <prop v="3x:0,0,0,0,0,0" k="size_map_unit_scale"/>
          <prop v="MM" k="size_unit"/>
          <prop v="1" k="vertical_anchor_point"/>
          <data_defined_properties>
            <Option type="Map">
              <Option value="" type="QString" name="name"/>
              <Option name="properties"/>
              <Option value="collection" type="QString" name="type"/>
            </Option>
          </data_defined_properties>
        </layer>
        <layer enabled="1" pass="0" locked="0" class="SimpleMarker">
          <Option type="Map">
            <Option value="0" type="QString" name="angle"/>
            <Option value="square" type="QString" name="cap_style"/>
            <Option value="26,150,65,255" type="QString" name="color"/>
            <Option value="1" type="QString" name="horizontal_anchor_point"/>
            <Option value="bevel" type="QString" name="joinstyle"/>
            <Option value="cross" type="QString" name="name"/>
            <Option value="0,0" type="QString" name="offset"/>
            <Option value="3x:0,0,0,0,0,0" type="QString" name="offset_map_unit_scale"/>
            <Option value="MM" type="QString" name="offset_unit"/>
            <Option value="26,150,65,255" type="QString" name="outline_color"/>
            <Option value="solid" type="QString" name="outline_style"/>
            <Option value="0.4" type="QString" name="outline_width"/>
            <Option value="3x:0,0,0,0,0,0" type="QString" name="outline_width_map_unit_scale"/>
            <Option value="MM" type="QString" name="outline_width_unit"/>
            <Option value="diameter" type="QString" name="scale_method"/>
            <Option value="6" type="QString" name="size"/>
            <Option value="3x:0,0,0,0,0,0" type="QString" name="size_map_unit_scale"/>
            <Option value="MM" type="QString" name="size_unit"/>
            <Option value="1" type="QString" name="vertical_anchor_point"/>
          </Option>
          <prop v="0" k="angle"/>
          <prop v="square" k="cap_style"/>
          <prop v="26,150,65,255" k="color"/>
          <prop v="1" k="horizontal_anchor_point"/>
          <prop v="bevel" k="joinstyle"/>
          <prop v="cross" k="name"/>
          <prop v="0,0" k="offset"/>
          <prop v="3x:0,0,0,0,0,0" k="offset_map_unit_scale"/>
          <prop v="MM" k="offset_unit"/>
          <prop v="26,150,65,255" k="outline_color"/>
          <prop v="solid" k="outline_style"/>
          <prop v="0.4" k="outline_width"/>
          <prop v="3x:0,0,0,0,0,0" k="outline_width_map_unit_scale"/>
          <prop v="MM" k="outline_width_unit"/>
          <prop v="diameter" k="scale_method"/>
          <prop v="6" k="size"/>
          <prop v="3x:0,0,0,0,0,0" k="size_map_unit_scale"/>
          <prop v="MM" k="size_unit"/>
          <prop v="1" k="vertical_anchor_point"/>
          <data_defined_properties>
            <Option type="Map">
              <Option value="" type="QString" name="name"/>
              <Option name="properties"/>
              <Option value="collection" type="QString" name="type"/>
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
      <text-style blendMode="0" fontWeight="50" allowHtml="0" textOrientation="horizontal" fontSizeMapUnitScale="3x:0,0,0,0,0,0" multilineHeight="1" fontLetterSpacing="0" fontKerning="1" fieldName="coalesce(&quot;gcp_name&quot;, format_number(&quot;score&quot;, 3))" legendString="Aa" fontSizeUnit="Point" fontItalic="0" fontSize="9" capitalization="0" fontWordSpacing="0" fontUnderline="0" textOpacity="1" isExpression="1" textColor="26,150,65,255" fontFamily="DejaVu LGC Sans" namedStyle="" previewBkgrdColor="255,255,255,255" fontStrikeout="0" useSubstitutions="0">
        <families/>
        <text-buffer bufferSizeUnits="MM" bufferNoFill="1" bufferDraw="1" bufferColor="255,255,255,255" bufferSize="0.80000000000000004" bufferOpacity="1" bufferJoinStyle="128" bufferSizeMapUnitScale="3x:0,0,0,0,0,0" bufferBlendMode="0"/>
        <text-mask maskSizeUnits="MM" maskEnabled="0" maskOpacity="1" maskJoinStyle="128" maskSize="1.5" maskType="0" maskSizeMapUnitScale="3x:0,0,0,0,0,0" maskedSymbolLayers=""/>
        <background shapeSizeUnit="MM" shapeOpacity="1" shapeSVGFile="" shapeJoinStyle="64" shapeDraw="0" shapeOffsetX="0" shapeBorderWidthUnit="MM" shapeType="0" shapeRotation="0" shapeOffsetY="0" shapeRotationType="0" shapeSizeMapUnitScale="3x:0,0,0,0,0,0" shapeBorderColor="128,128,128,255" shapeSizeX="0" shapeRadiiMapUnitScale="3x:0,0,0,0,0,0" shapeOffsetMapUnitScale="3x:0,0,0,0,0,0" shapeSizeY="0" shapeRadiiY="0" shapeFillColor="255,255,255,255" shapeSizeType="0" shapeBorderWidthMapUnitScale="3x:0,0,0,0,0,0" shapeRadiiX="0" shapeBlendMode="0" shapeOffsetUnit="MM" shapeRadiiUnit="MM" shapeBorderWidth="0">
          <symbol alpha="1" clip_to_extent="1" force_rhr="0" type="fill" name="fillSymbol">
            <data_defined_properties>
              <Option type="Map">
                <Option value="" type="QString" name="name"/>
                <Option name="properties"/>
                <Option value="collection" type="QString" name="type"/>
              </Option>
            </data_defined_properties>
            <layer enabled="1" pass="0" locked="0" class="SimpleFill">
              <Option type="Map">
                <Option value="3x:0,0,0,0,0,0" type="QString" name="border_width_map_unit_scale"/>
                <Option value="255,255,255,255" type="QString" name="color"/>
                <Option value="bevel" type="QString" name="joinstyle"/>
                <Option value="0,0" type="QString" name="offset"/>
                <Option value="3x:0,0,0,0,0,0" type="QString" name="offset_map_unit_scale"/>
                <Option value="MM" type="QString" name="offset_unit"/>
                <Option value="128,128,128,255" type="QString" name="outline_color"/>
                <Option value="no" type="QString" name="outline_style"/>
                <Option value="0" type="QString" name="outline_width"/>
                <Option value="MM" type="QString" name="outline_width_unit"/>
                <Option value="solid" type="QString" name="style"/>
              </Option>
              <prop v="3x:0,0,0,0,0,0" k="border_width_map_unit_scale"/>
              <prop v="255,255,255,255" k="color"/>
              <prop v="bevel" k="joinstyle"/>
              <prop v="0,0" k="offset"/>
              <prop v="3x:0,0,0,0,0,0" k="offset_map_unit_scale"/>
              <prop v="MM" k="offset_unit"/>
              <prop v="128,128,128,255" k="outline_color"/>
              <prop v="no" k="outline_style"/>
              <prop v="0" k="outline_width"/>
              <prop v="MM" k="outline_width_unit"/>
              <prop v="solid" k="style"/>
              <data_defined_properties>
                <Option type="Map">
                  <Option value="" type="QString" name="name"/>
                  <Option name="properties"/>
                  <Option value="collection" type="QString" name="type"/>
                </Option>
              </data_defined_properties>
            </layer>
          </symbol>
        </background>
        <shadow shadowOffsetGlobal="1" shadowUnder="0" shadowColor="0,0,0,255" shadowBlendMode="6" shadowDraw="0" shadowRadius="1.5" shadowOffsetMapUnitScale="3x:0,0,0,0,0,0" shadowOpacity="0.69999999999999996" shadowOffsetAngle="135" shadowOffsetDist="1" shadowRadiusAlphaOnly="0" shadowScale="100" shadowRadiusUnit="MM" shadowRadiusMapUnitScale="3x:0,0,0,0,0,0" shadowOffsetUnit="MM"/>
        <dd_properties>
          <Option type="Map">
            <Option value="" type="QString" name="name"/>
            <Option name="properties"/>
            <Option value="collection" type="QString" name="type"/>
          </Option>
        </dd_properties>
        <substitutions/>
      </text-style>
      <text-format formatNumbers="0" wrapChar="" multilineAlign="3" leftDirectionSymbol="&lt;" useMaxLineLengthForAutoWrap="1" rightDirectionSymbol=">" placeDirectionSymbol="0" decimals="3" plussign="0" autoWrapLength="0" reverseDirectionSymbol="0" addDirectionSymbol="0"/>
      <placement centroidInside="0" maxCurvedCharAngleIn="25" fitInPolygonOnly="0" lineAnchorClipping="0" dist="0" overrunDistance="0" geometryGeneratorType="PointGeometry" predefinedPositionOrder="TR,TL,BR,BL,R,L,TSR,BSR" distMapUnitScale="3x:0,0,0,0,0,0" placement="0" lineAnchorType="0" centroidWhole="0" distUnits="MM" rotationAngle="0" preserveRotation="1" offsetUnits="MM" yOffset="0" quadOffset="4" priority="5" repeatDistanceMapUnitScale="3x:0,0,0,0,0,0" geometryGeneratorEnabled="0" repeatDistance="0" layerType="UnknownGeometry" labelOffsetMapUnitScale="3x:0,0,0,0,0,0" overrunDistanceMapUnitScale="3x:0,0,0,0,0,0" repeatDistanceUnits="MM" rotationUnit="AngleDegrees" offsetType="0" xOffset="0" overrunDistanceUnit="MM" maxCurvedCharAngleOut="-25" lineAnchorPercent="0.5" placementFlags="10" polygonPlacementFlags="2" geometryGenerator=""/>
      <rendering minFeatureSize="0" zIndex="0" scaleMin="0" obstacleFactor="1" unplacedVisibility="0" fontMaxPixelSize="10000" scaleVisibility="0" scaleMax="0" fontMinPixelSize="0" labelPerPart="0" mergeLines="0" drawLabels="1" maxNumLabels="2000" fontLimitPixelSize="0" displayAll="0" obstacle="1" obstacleType="1" upsidedownLabels="0" limitNumLabels="0"/>
      <dd_properties>
        <Option type="Map">
          <Option value="" type="QString" name="name"/>
          <Option name="properties"/>
          <Option value="collection" type="QString" name="type"/>
        </Option>
      </dd_properties>
      <callout type="simple">
        <Option type="Map">
          <Option value="pole_of_inaccessibility" type="QString" name="anchorPoint"/>
          <Option value="0" type="int" name="blendMode"/>
          <Option type="Map" name="ddProperties">
            <Option value="" type="QString" name="name"/>
            <Option name="properties"/>
            <Option value="collection" type="QString" name="type"/>
          </Option>
          <Option value="false" type="bool" name="drawToAllParts"/>
          <Option value="0" type="QString" name="enabled"/>
          <Option value="point_on_exterior" type="QString" name="labelAnchorPoint"/>
          <Option value="&lt;symbol alpha=&quot;1&quot; clip_to_extent=&quot;1&quot; force_rhr=&quot;0&quot; type=&quot;line&quot; name=&quot;symbol&quot;>&lt;data_defined_properties>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;&quot; type=&quot;QString&quot; name=&quot;name&quot;/>&lt;Option name=&quot;properties&quot;/>&lt;Option value=&quot;collection&quot; type=&quot;QString&quot; name=&quot;type&quot;/>&lt;/Option>&lt;/data_defined_properties>&lt;layer enabled=&quot;1&quot; pass=&quot;0&quot; locked=&quot;0&quot; class=&quot;SimpleLine&quot;>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;align_dash_pattern&quot;/>&lt;Option value=&quot;square&quot; type=&quot;QString&quot; name=&quot;capstyle&quot;/>&lt;Option value=&quot;5;2&quot; type=&quot;QString&quot; name=&quot;customdash&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;customdash_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;customdash_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;dash_pattern_offset&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;dash_pattern_offset_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;dash_pattern_offset_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;draw_inside_polygon&quot;/>&lt;Option value=&quot;bevel&quot; type=&quot;QString&quot; name=&quot;joinstyle&quot;/>&lt;Option value=&quot;60,60,60,255&quot; type=&quot;QString&quot; name=&quot;line_color&quot;/>&lt;Option value=&quot;solid&quot; type=&quot;QString&quot; name=&quot;line_style&quot;/>&lt;Option value=&quot;0.3&quot; type=&quot;QString&quot; name=&quot;line_width&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;line_width_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;offset&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;offset_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;offset_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;ring_filter&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;trim_distance_end&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;trim_distance_end_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;trim_distance_end_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;trim_distance_start&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;trim_distance_start_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;trim_distance_start_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;tweak_dash_pattern_on_corners&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;use_custom_dash&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;width_map_unit_scale&quot;/>&lt;/Option>&lt;prop v=&quot;0&quot; k=&quot;align_dash_pattern&quot;/>&lt;prop v=&quot;square&quot; k=&quot;capstyle&quot;/>&lt;prop v=&quot;5;2&quot; k=&quot;customdash&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;customdash_map_unit_scale&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;customdash_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;dash_pattern_offset&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;dash_pattern_offset_map_unit_scale&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;dash_pattern_offset_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;draw_inside_polygon&quot;/>&lt;prop v=&quot;bevel&quot; k=&quot;joinstyle&quot;/>&lt;prop v=&quot;60,60,60,255&quot; k=&quot;line_color&quot;/>&lt;prop v=&quot;solid&quot; k=&quot;line_style&quot;/>&lt;prop v=&quot;0.3&quot; k=&quot;line_width&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;line_width_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;offset&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;offset_map_unit_scale&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;offset_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;ring_filter&quot;/>&lt;prop v=&quot;0&quot; k=&quot;trim_distance_end&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;trim_distance_end_map_unit_scale&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;trim_distance_end_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;trim_distance_start&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;trim_distance_start_map_unit_scale&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;trim_distance_start_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;tweak_dash_pattern_on_corners&quot;/>&lt;prop v=&quot;0&quot; k=&quot;use_custom_dash&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;width_map_unit_scale&quot;/>&lt;data_defined_properties>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;&quot; type=&quot;QString&quot; name=&quot;name&quot;/>&lt;Option name=&quot;properties&quot;/>&lt;Option value=&quot;collection&quot; type=&quot;QString&quot; name=&quot;type&quot;/>&lt;/Option>&lt;/data_defined_properties>&lt;/layer>&lt;/symbol>" type="QString" name="lineSymbol"/>
          <Option value="0" type="double" name="minLength"/>
          <Option value="3x:0,0,0,0,0,0" type="QString" name="minLengthMapUnitScale"/>
          <Option value="MM" type="QString" name="minLengthUnit"/>
          <Option value="0" type="double" name="offsetFromAnchor"/>
          <Option value="3x:0,0,0,0,0,0" type="QString" name="offsetFromAnchorMapUnitScale"/>
          <Option value="MM" type="QString" name="offsetFromAnchorUnit"/>
          <Option value="0" type="double" name="offsetFromLabel"/>
          <Option value="3x:0,0,0,0,0,0" type="QString" name="offsetFromLabelMapUnitScale"/>
          <Option value="MM" type="QString" name="offsetFromLabelUnit"/>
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
    <field configurationFlags="None" name="image">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="gcp_name">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="pixel_x">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="pixel_y">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="detected_x">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="2" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="detected_y">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="2" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="predicted_x">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="2" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="predicted_y">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="2" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="offset_px">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="2" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="score">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="3" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="sigma_px">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="3" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="scale">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="3" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="angle_deg">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="1" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="template">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="marker_id">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="exif_orientation">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="survey_x">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="survey_y">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="survey_z">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="projected_x">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="3" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="projected_y">
      <editWidget type="Range">
        <config>
          <Option type="Map">
            <Option value="true" type="bool" name="AllowNull"/>
            <Option value="1e+15" type="double" name="Max"/>
            <Option value="-1e+15" type="double" name="Min"/>
            <Option value="3" type="int" name="Precision"/>
            <Option value="1" type="double" name="Step"/>
            <Option value="SpinBox" type="QString" name="Style"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="local_crs">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="status">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="reason">
      <editWidget type="ValueMap">
        <config>
          <Option type="Map">
            <Option type="List" name="map">
              <Option type="Map">
                <Option value="no_georeference" type="QString" name="Raster without georeference"/>
              </Option>
              <Option type="Map">
                <Option value="nodata" type="QString" name="Target touches empty pixels"/>
              </Option>
              <Option type="Map">
                <Option value="out_of_crs_area" type="QString" name="Outside the CRS's area of use"/>
              </Option>
              <Option type="Map">
                <Option value="outside_aoi" type="QString" name="Outside the area of interest"/>
              </Option>
              <Option type="Map">
                <Option value="low_confidence" type="QString" name="Weak or uncertain match"/>
              </Option>
              <Option type="Map">
                <Option value="ambiguous" type="QString" name="Could be another target type"/>
              </Option>
              <Option type="Map">
                <Option value="duplicate" type="QString" name="Second hit on one target"/>
              </Option>
              <Option type="Map">
                <Option value="unmatched_detection" type="QString" name="No surveyed point nearby"/>
              </Option>
              <Option type="Map">
                <Option value="code_far_from_survey" type="QString" name="Code names a distant GCP"/>
              </Option>
              <Option type="Map">
                <Option value="ambiguous_match" type="QString" name="Identity uncertain"/>
              </Option>
              <Option type="Map">
                <Option value="residual_exceeds_budget" type="QString" name="Too far from its surveyed point"/>
              </Option>
              <Option type="Map">
                <Option value="frame_fit_outlier" type="QString" name="Disagrees with the frame's other GCPs"/>
              </Option>
              <Option type="Map">
                <Option value="inconsistent_across_frames" type="QString" name="Looks different in other frames"/>
              </Option>
              <Option type="Map">
                <Option value="unassigned_detection" type="QString" name="Target not predicted here"/>
              </Option>
              <Option type="Map">
                <Option value="unconfirmed_observation" type="QString" name="Seen once, nothing to check it"/>
              </Option>
              <Option type="Map">
                <Option value="not_enough_geometry" type="QString" name="Too few targets to name it"/>
              </Option>
              <Option type="Map">
                <Option value="frame_not_connected" type="QString" name="Frame overlaps no other frame"/>
              </Option>
            </Option>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="reasons">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="candidates">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="chip">
      <editWidget type="ExternalResource">
        <config>
          <Option type="Map">
            <Option value="1" type="int" name="DocumentViewer"/>
            <Option value="192" type="int" name="DocumentViewerHeight"/>
            <Option value="192" type="int" name="DocumentViewerWidth"/>
            <Option value="true" type="bool" name="FileWidget"/>
            <Option value="false" type="bool" name="FileWidgetButton"/>
            <Option value="0" type="int" name="RelativeStorage"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="accept">
      <editWidget type="CheckBox">
        <config>
          <Option type="Map">
            <Option value="" type="QString" name="CheckedState"/>
            <Option value="0" type="int" name="TextDisplayMethod"/>
            <Option value="" type="QString" name="UncheckedState"/>
          </Option>
        </config>
      </editWidget>
    </field>
    <field configurationFlags="None" name="note">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
  </fieldConfiguration>
  <aliases>
    <alias index="0" field="image" name="Frame"/>
    <alias index="1" field="gcp_name" name="GCP"/>
    <alias index="2" field="pixel_x" name="Pixel x"/>
    <alias index="3" field="pixel_y" name="Pixel y"/>
    <alias index="4" field="detected_x" name="Detected x (px)"/>
    <alias index="5" field="detected_y" name="Detected y (px)"/>
    <alias index="6" field="predicted_x" name="Predicted x (px)"/>
    <alias index="7" field="predicted_y" name="Predicted y (px)"/>
    <alias index="8" field="offset_px" name="Offset from prediction (px)"/>
    <alias index="9" field="score" name="Score"/>
    <alias index="10" field="sigma_px" name="Sigma (px)"/>
    <alias index="11" field="scale" name="Scale"/>
    <alias index="12" field="angle_deg" name="Angle (°)"/>
    <alias index="13" field="template" name="Template"/>
    <alias index="14" field="marker_id" name="Code"/>
    <alias index="15" field="exif_orientation" name="EXIF orientation"/>
    <alias index="16" field="survey_x" name="Surveyed x"/>
    <alias index="17" field="survey_y" name="Surveyed y"/>
    <alias index="18" field="survey_z" name="Surveyed height"/>
    <alias index="19" field="projected_x" name="Easting"/>
    <alias index="20" field="projected_y" name="Northing"/>
    <alias index="21" field="local_crs" name="Local CRS"/>
    <alias index="22" field="status" name="Status"/>
    <alias index="23" field="reason" name="Reason"/>
    <alias index="24" field="reasons" name="All reasons"/>
    <alias index="25" field="candidates" name="Candidate GCPs"/>
    <alias index="26" field="chip" name="Chip"/>
    <alias index="27" field="accept" name="Accept as control"/>
    <alias index="28" field="note" name="Note"/>
  </aliases>
  <defaults>
    <default applyOnUpdate="0" field="image" expression=""/>
    <default applyOnUpdate="0" field="gcp_name" expression=""/>
    <default applyOnUpdate="0" field="pixel_x" expression=""/>
    <default applyOnUpdate="0" field="pixel_y" expression=""/>
    <default applyOnUpdate="0" field="detected_x" expression=""/>
    <default applyOnUpdate="0" field="detected_y" expression=""/>
    <default applyOnUpdate="0" field="predicted_x" expression=""/>
    <default applyOnUpdate="0" field="predicted_y" expression=""/>
    <default applyOnUpdate="0" field="offset_px" expression=""/>
    <default applyOnUpdate="0" field="score" expression=""/>
    <default applyOnUpdate="0" field="sigma_px" expression=""/>
    <default applyOnUpdate="0" field="scale" expression=""/>
    <default applyOnUpdate="0" field="angle_deg" expression=""/>
    <default applyOnUpdate="0" field="template" expression=""/>
    <default applyOnUpdate="0" field="marker_id" expression=""/>
    <default applyOnUpdate="0" field="exif_orientation" expression=""/>
    <default applyOnUpdate="0" field="survey_x" expression=""/>
    <default applyOnUpdate="0" field="survey_y" expression=""/>
    <default applyOnUpdate="0" field="survey_z" expression=""/>
    <default applyOnUpdate="0" field="projected_x" expression=""/>
    <default applyOnUpdate="0" field="projected_y" expression=""/>
    <default applyOnUpdate="0" field="local_crs" expression=""/>
    <default applyOnUpdate="0" field="status" expression=""/>
    <default applyOnUpdate="0" field="reason" expression=""/>
    <default applyOnUpdate="0" field="reasons" expression=""/>
    <default applyOnUpdate="0" field="candidates" expression=""/>
    <default applyOnUpdate="0" field="chip" expression=""/>
    <default applyOnUpdate="0" field="accept" expression=""/>
    <default applyOnUpdate="0" field="note" expression=""/>
  </defaults>
  <constraints>
    <constraint unique_strength="0" exp_strength="0" field="image" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="gcp_name" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="pixel_x" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="pixel_y" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="detected_x" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="detected_y" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="predicted_x" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="predicted_y" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="offset_px" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="score" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="sigma_px" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="scale" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="angle_deg" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="template" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="marker_id" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="exif_orientation" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="survey_x" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="survey_y" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="survey_z" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="projected_x" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="projected_y" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="local_crs" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="status" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="reason" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="reasons" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="candidates" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="chip" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="accept" notnull_strength="0" constraints="0"/>
    <constraint unique_strength="0" exp_strength="0" field="note" notnull_strength="0" constraints="0"/>
  </constraints>
  <constraintExpressions>
    <constraint desc="" field="image" exp=""/>
    <constraint desc="" field="gcp_name" exp=""/>
    <constraint desc="" field="pixel_x" exp=""/>
    <constraint desc="" field="pixel_y" exp=""/>
    <constraint desc="" field="detected_x" exp=""/>
    <constraint desc="" field="detected_y" exp=""/>
    <constraint desc="" field="predicted_x" exp=""/>
    <constraint desc="" field="predicted_y" exp=""/>
    <constraint desc="" field="offset_px" exp=""/>
    <constraint desc="" field="score" exp=""/>
    <constraint desc="" field="sigma_px" exp=""/>
    <constraint desc="" field="scale" exp=""/>
    <constraint desc="" field="angle_deg" exp=""/>
    <constraint desc="" field="template" exp=""/>
    <constraint desc="" field="marker_id" exp=""/>
    <constraint desc="" field="exif_orientation" exp=""/>
    <constraint desc="" field="survey_x" exp=""/>
    <constraint desc="" field="survey_y" exp=""/>
    <constraint desc="" field="survey_z" exp=""/>
    <constraint desc="" field="projected_x" exp=""/>
    <constraint desc="" field="projected_y" exp=""/>
    <constraint desc="" field="local_crs" exp=""/>
    <constraint desc="" field="status" exp=""/>
    <constraint desc="" field="reason" exp=""/>
    <constraint desc="" field="reasons" exp=""/>
    <constraint desc="" field="candidates" exp=""/>
    <constraint desc="" field="chip" exp=""/>
    <constraint desc="" field="accept" exp=""/>
    <constraint desc="" field="note" exp=""/>
  </constraintExpressions>
  <expressionfields/>
  <attributeactions>
    <actionsetting icon="" isEnabledOnlyWhenEditable="0" id="{6c0f8d0e-3b1a-4c52-9d55-0a1b2c3d4e01}" shortTitle="Review marker" action="from qgis.utils import iface, plugins&#xa;plugin = plugins.get(&quot;gcp_detect&quot;)&#xa;if plugin is None:&#xa;    iface.messageBar().pushWarning(&quot;GCP Detect&quot;, &quot;Enable the GCP Detect plugin to use its review panel&quot;)&#xa;else:&#xa;    plugin.open_review(&quot;[% @layer_id %]&quot;, [% $id %])&#xa;" capture="0" type="1" notificationMessage="" name="Review this marker in the GCP review panel">
      <actionScope id="Canvas"/>
      <actionScope id="Feature"/>
    </actionsetting>
    <actionsetting icon="" isEnabledOnlyWhenEditable="0" id="{6c0f8d0e-3b1a-4c52-9d55-0a1b2c3d4e02}" shortTitle="Review panel" action="from qgis.utils import iface, plugins&#xa;plugin = plugins.get(&quot;gcp_detect&quot;)&#xa;if plugin is None:&#xa;    iface.messageBar().pushWarning(&quot;GCP Detect&quot;, &quot;Enable the GCP Detect plugin to use its review panel&quot;)&#xa;else:&#xa;    plugin.open_review(&quot;[% @layer_id %]&quot;)&#xa;" capture="0" type="1" notificationMessage="" name="Open the GCP review panel on this layer">
      <actionScope id="Layer"/>
    </actionsetting>
  </attributeactions>
  <attributetableconfig sortOrder="0" sortExpression="" actionWidgetStyle="dropDown">
    <columns>
      <column hidden="0" type="field" width="-1" name="accept"/>
      <column hidden="0" type="field" width="200" name="note"/>
      <column hidden="0" type="field" width="-1" name="gcp_name"/>
      <column hidden="0" type="field" width="-1" name="status"/>
      <column hidden="0" type="field" width="240" name="reason"/>
      <column hidden="0" type="field" width="-1" name="score"/>
      <column hidden="0" type="field" width="-1" name="sigma_px"/>
      <column hidden="0" type="field" width="200" name="image"/>
      <column hidden="0" type="field" width="-1" name="pixel_x"/>
      <column hidden="0" type="field" width="-1" name="pixel_y"/>
      <column hidden="0" type="field" width="-1" name="detected_x"/>
      <column hidden="0" type="field" width="-1" name="detected_y"/>
      <column hidden="0" type="field" width="-1" name="predicted_x"/>
      <column hidden="0" type="field" width="-1" name="predicted_y"/>
      <column hidden="0" type="field" width="-1" name="offset_px"/>
      <column hidden="0" type="field" width="-1" name="scale"/>
      <column hidden="0" type="field" width="-1" name="angle_deg"/>
      <column hidden="0" type="field" width="-1" name="template"/>
      <column hidden="0" type="field" width="-1" name="marker_id"/>
      <column hidden="0" type="field" width="-1" name="exif_orientation"/>
      <column hidden="0" type="field" width="-1" name="survey_x"/>
      <column hidden="0" type="field" width="-1" name="survey_y"/>
      <column hidden="0" type="field" width="-1" name="survey_z"/>
      <column hidden="0" type="field" width="-1" name="projected_x"/>
      <column hidden="0" type="field" width="-1" name="projected_y"/>
      <column hidden="0" type="field" width="-1" name="local_crs"/>
      <column hidden="0" type="field" width="240" name="reasons"/>
      <column hidden="0" type="field" width="-1" name="candidates"/>
      <column hidden="0" type="field" width="200" name="chip"/>
      <column hidden="1" type="actions" width="-1"/>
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
    <attributeEditorContainer visibilityExpressionEnabled="0" groupBox="1" columnCount="1" showLabel="1" visibilityExpression="" name="Your decision">
      <attributeEditorField index="27" showLabel="1" name="accept"/>
      <attributeEditorField index="28" showLabel="1" name="note"/>
      <attributeEditorField index="2" showLabel="1" name="pixel_x"/>
      <attributeEditorField index="3" showLabel="1" name="pixel_y"/>
      <attributeEditorField index="1" showLabel="1" name="gcp_name"/>
    </attributeEditorContainer>
    <attributeEditorContainer visibilityExpressionEnabled="0" groupBox="1" columnCount="1" showLabel="1" visibilityExpression="" name="Why it is here">
      <attributeEditorField index="22" showLabel="1" name="status"/>
      <attributeEditorField index="23" showLabel="1" name="reason"/>
      <attributeEditorField index="24" showLabel="1" name="reasons"/>
      <attributeEditorField index="25" showLabel="1" name="candidates"/>
    </attributeEditorContainer>
    <attributeEditorContainer visibilityExpressionEnabled="0" groupBox="1" columnCount="1" showLabel="1" visibilityExpression="" name="Chip">
      <attributeEditorField index="26" showLabel="1" name="chip"/>
    </attributeEditorContainer>
    <attributeEditorContainer visibilityExpressionEnabled="0" groupBox="1" columnCount="1" showLabel="1" visibilityExpression="" name="Measurement">
      <attributeEditorField index="9" showLabel="1" name="score"/>
      <attributeEditorField index="10" showLabel="1" name="sigma_px"/>
      <attributeEditorField index="8" showLabel="1" name="offset_px"/>
      <attributeEditorField index="4" showLabel="1" name="detected_x"/>
      <attributeEditorField index="5" showLabel="1" name="detected_y"/>
      <attributeEditorField index="6" showLabel="1" name="predicted_x"/>
      <attributeEditorField index="7" showLabel="1" name="predicted_y"/>
      <attributeEditorField index="11" showLabel="1" name="scale"/>
      <attributeEditorField index="12" showLabel="1" name="angle_deg"/>
      <attributeEditorField index="13" showLabel="1" name="template"/>
      <attributeEditorField index="14" showLabel="1" name="marker_id"/>
    </attributeEditorContainer>
    <attributeEditorContainer visibilityExpressionEnabled="0" groupBox="1" columnCount="1" showLabel="1" visibilityExpression="" name="Position">
      <attributeEditorField index="0" showLabel="1" name="image"/>
      <attributeEditorField index="15" showLabel="1" name="exif_orientation"/>
      <attributeEditorField index="16" showLabel="1" name="survey_x"/>
      <attributeEditorField index="17" showLabel="1" name="survey_y"/>
      <attributeEditorField index="18" showLabel="1" name="survey_z"/>
      <attributeEditorField index="19" showLabel="1" name="projected_x"/>
      <attributeEditorField index="20" showLabel="1" name="projected_y"/>
      <attributeEditorField index="21" showLabel="1" name="local_crs"/>
    </attributeEditorContainer>
  </attributeEditorForm>
  <editable>
    <field editable="1" name="accept"/>
    <field editable="0" name="angle_deg"/>
    <field editable="0" name="candidates"/>
    <field editable="0" name="chip"/>
    <field editable="0" name="detected_x"/>
    <field editable="0" name="detected_y"/>
    <field editable="0" name="exif_orientation"/>
    <field editable="1" name="gcp_name"/>
    <field editable="0" name="image"/>
    <field editable="0" name="local_crs"/>
    <field editable="0" name="marker_id"/>
    <field editable="1" name="note"/>
    <field editable="0" name="offset_px"/>
    <field editable="1" name="pixel_x"/>
    <field editable="1" name="pixel_y"/>
    <field editable="0" name="predicted_x"/>
    <field editable="0" name="predicted_y"/>
    <field editable="0" name="projected_x"/>
    <field editable="0" name="projected_y"/>
    <field editable="0" name="reason"/>
    <field editable="0" name="reasons"/>
    <field editable="0" name="scale"/>
    <field editable="0" name="score"/>
    <field editable="0" name="sigma_px"/>
    <field editable="0" name="status"/>
    <field editable="1" name="survey_x"/>
    <field editable="1" name="survey_y"/>
    <field editable="1" name="survey_z"/>
    <field editable="0" name="template"/>
  </editable>
  <labelOnTop>
    <field labelOnTop="1" name="chip"/>
  </labelOnTop>
  <reuseLastValue/>
  <dataDefinedFieldProperties/>
  <widgets/>
  <previewExpression>coalesce("gcp_name", 'row ' || $id)</previewExpression>
  <mapTip>&lt;b>[% coalesce("gcp_name", 'no GCP name') %]&lt;/b> · [% "status" %] · [% CASE WHEN "accept" IS NULL THEN 'undecided' WHEN "accept" THEN 'accepted' ELSE 'rejected' END %]&lt;br>&lt;b>[% represent_value("reason") %]&lt;/b>&lt;br>score [% format_number("score", 3) %] · sigma [% format_number("sigma_px", 3) %] px&lt;br>[% "image" %] pixel [% format_number("pixel_x", 2) %], [% format_number("pixel_y", 2) %][% CASE WHEN "chip" IS NOT NULL THEN '&lt;br>&lt;img src="file://' || "chip" || '" width="128">' END %][% CASE WHEN "note" IS NOT NULL THEN '&lt;br>&lt;i>' || "note" || '&lt;/i>' END %]</mapTip>
  <layerGeometryType>0</layerGeometryType>
</qgis>
