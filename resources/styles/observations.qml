<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>
<qgis maxScale="0" labelsEnabled="1" simplifyDrawingHints="1" styleCategories="AllStyleCategories" symbologyReferenceScale="-1" simplifyAlgorithm="0" simplifyMaxScale="1" readOnly="0" simplifyDrawingTol="1" simplifyLocal="1" hasScaleBasedVisibilityFlag="0" minScale="100000000" version="3.22.16-Białowieża">
  <flags>
    <Identifiable>1</Identifiable>
    <Removable>1</Removable>
    <Searchable>1</Searchable>
    <Private>0</Private>
  </flags>
  <temporal startExpression="" endField="" durationField="" startField="" accumulate="0" enabled="0" fixedDuration="0" endExpression="" mode="0" durationUnit="min" limitMode="0">
    <fixedRange>
      <start></start>
      <end></end>
    </fixedRange>
  </temporal>
  <renderer-v2 forceraster="0" type="singleSymbol" referencescale="-1" symbollevels="0" enableorderby="0">
    <symbols>
      <symbol clip_to_extent="1" type="marker" name="0" force_rhr="0" alpha="1">
        <data_defined_properties>
          <Option type="Map">
            <Option value="" type="QString" name="name"/>
            <Option name="properties"/>
            <Option value="collection" type="QString" name="type"/>
          </Option>
        </data_defined_properties>
        <layer locked="0" pass="0" enabled="1" class="SimpleMarker">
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
        <layer locked="0" pass="0" enabled="1" class="SimpleMarker">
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
      <text-style fontSizeMapUnitScale="3x:0,0,0,0,0,0" textOpacity="1" fontFamily="DejaVu LGC Sans" fontStrikeout="0" allowHtml="0" fontSize="9" capitalization="0" textColor="26,150,65,255" fontKerning="1" fieldName="coalesce(&quot;gcp_name&quot;, format_number(&quot;score&quot;, 3))" legendString="Aa" fontSizeUnit="Point" fontUnderline="0" useSubstitutions="0" namedStyle="" textOrientation="horizontal" previewBkgrdColor="255,255,255,255" fontWeight="50" multilineHeight="1" fontWordSpacing="0" fontItalic="0" fontLetterSpacing="0" isExpression="1" blendMode="0">
        <families/>
        <text-buffer bufferNoFill="1" bufferColor="255,255,255,255" bufferDraw="1" bufferSizeMapUnitScale="3x:0,0,0,0,0,0" bufferJoinStyle="128" bufferSize="0.80000000000000004" bufferSizeUnits="MM" bufferBlendMode="0" bufferOpacity="1"/>
        <text-mask maskSizeUnits="MM" maskType="0" maskSize="1.5" maskOpacity="1" maskSizeMapUnitScale="3x:0,0,0,0,0,0" maskJoinStyle="128" maskedSymbolLayers="" maskEnabled="0"/>
        <background shapeSVGFile="" shapeRotationType="0" shapeBorderColor="128,128,128,255" shapeOpacity="1" shapeRotation="0" shapeOffsetMapUnitScale="3x:0,0,0,0,0,0" shapeSizeUnit="MM" shapeOffsetUnit="MM" shapeJoinStyle="64" shapeBlendMode="0" shapeFillColor="255,255,255,255" shapeSizeX="0" shapeOffsetX="0" shapeSizeMapUnitScale="3x:0,0,0,0,0,0" shapeRadiiY="0" shapeSizeY="0" shapeBorderWidthUnit="MM" shapeSizeType="0" shapeDraw="0" shapeRadiiMapUnitScale="3x:0,0,0,0,0,0" shapeOffsetY="0" shapeBorderWidthMapUnitScale="3x:0,0,0,0,0,0" shapeRadiiX="0" shapeRadiiUnit="MM" shapeType="0" shapeBorderWidth="0">
          <symbol clip_to_extent="1" type="fill" name="fillSymbol" force_rhr="0" alpha="1">
            <data_defined_properties>
              <Option type="Map">
                <Option value="" type="QString" name="name"/>
                <Option name="properties"/>
                <Option value="collection" type="QString" name="type"/>
              </Option>
            </data_defined_properties>
            <layer locked="0" pass="0" enabled="1" class="SimpleFill">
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
        <shadow shadowOffsetDist="1" shadowOffsetMapUnitScale="3x:0,0,0,0,0,0" shadowOffsetUnit="MM" shadowColor="0,0,0,255" shadowRadiusMapUnitScale="3x:0,0,0,0,0,0" shadowUnder="0" shadowOffsetAngle="135" shadowOffsetGlobal="1" shadowRadius="1.5" shadowRadiusUnit="MM" shadowBlendMode="6" shadowRadiusAlphaOnly="0" shadowDraw="0" shadowOpacity="0.69999999999999996" shadowScale="100"/>
        <dd_properties>
          <Option type="Map">
            <Option value="" type="QString" name="name"/>
            <Option name="properties"/>
            <Option value="collection" type="QString" name="type"/>
          </Option>
        </dd_properties>
        <substitutions/>
      </text-style>
      <text-format wrapChar="" multilineAlign="3" reverseDirectionSymbol="0" autoWrapLength="0" decimals="3" leftDirectionSymbol="&lt;" placeDirectionSymbol="0" plussign="0" addDirectionSymbol="0" rightDirectionSymbol=">" useMaxLineLengthForAutoWrap="1" formatNumbers="0"/>
      <placement priority="5" repeatDistanceMapUnitScale="3x:0,0,0,0,0,0" placement="0" lineAnchorPercent="0.5" polygonPlacementFlags="2" distMapUnitScale="3x:0,0,0,0,0,0" overrunDistance="0" fitInPolygonOnly="0" repeatDistanceUnits="MM" repeatDistance="0" predefinedPositionOrder="TR,TL,BR,BL,R,L,TSR,BSR" geometryGenerator="" dist="0" overrunDistanceMapUnitScale="3x:0,0,0,0,0,0" quadOffset="4" geometryGeneratorType="PointGeometry" centroidInside="0" distUnits="MM" offsetUnits="MM" lineAnchorType="0" offsetType="0" layerType="UnknownGeometry" rotationUnit="AngleDegrees" maxCurvedCharAngleOut="-25" overrunDistanceUnit="MM" rotationAngle="0" maxCurvedCharAngleIn="25" xOffset="0" yOffset="0" placementFlags="10" lineAnchorClipping="0" geometryGeneratorEnabled="0" labelOffsetMapUnitScale="3x:0,0,0,0,0,0" centroidWhole="0" preserveRotation="1"/>
      <rendering scaleVisibility="0" fontLimitPixelSize="0" limitNumLabels="0" obstacleFactor="1" maxNumLabels="2000" labelPerPart="0" displayAll="0" upsidedownLabels="0" scaleMin="0" minFeatureSize="0" zIndex="0" scaleMax="0" unplacedVisibility="0" obstacle="1" obstacleType="1" fontMaxPixelSize="10000" fontMinPixelSize="0" drawLabels="1" mergeLines="0"/>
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
          <Option value="&lt;symbol clip_to_extent=&quot;1&quot; type=&quot;line&quot; name=&quot;symbol&quot; force_rhr=&quot;0&quot; alpha=&quot;1&quot;>&lt;data_defined_properties>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;&quot; type=&quot;QString&quot; name=&quot;name&quot;/>&lt;Option name=&quot;properties&quot;/>&lt;Option value=&quot;collection&quot; type=&quot;QString&quot; name=&quot;type&quot;/>&lt;/Option>&lt;/data_defined_properties>&lt;layer locked=&quot;0&quot; pass=&quot;0&quot; enabled=&quot;1&quot; class=&quot;SimpleLine&quot;>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;align_dash_pattern&quot;/>&lt;Option value=&quot;square&quot; type=&quot;QString&quot; name=&quot;capstyle&quot;/>&lt;Option value=&quot;5;2&quot; type=&quot;QString&quot; name=&quot;customdash&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;customdash_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;customdash_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;dash_pattern_offset&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;dash_pattern_offset_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;dash_pattern_offset_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;draw_inside_polygon&quot;/>&lt;Option value=&quot;bevel&quot; type=&quot;QString&quot; name=&quot;joinstyle&quot;/>&lt;Option value=&quot;60,60,60,255&quot; type=&quot;QString&quot; name=&quot;line_color&quot;/>&lt;Option value=&quot;solid&quot; type=&quot;QString&quot; name=&quot;line_style&quot;/>&lt;Option value=&quot;0.3&quot; type=&quot;QString&quot; name=&quot;line_width&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;line_width_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;offset&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;offset_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;offset_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;ring_filter&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;trim_distance_end&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;trim_distance_end_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;trim_distance_end_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;trim_distance_start&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;trim_distance_start_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;trim_distance_start_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;tweak_dash_pattern_on_corners&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;use_custom_dash&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;width_map_unit_scale&quot;/>&lt;/Option>&lt;prop v=&quot;0&quot; k=&quot;align_dash_pattern&quot;/>&lt;prop v=&quot;square&quot; k=&quot;capstyle&quot;/>&lt;prop v=&quot;5;2&quot; k=&quot;customdash&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;customdash_map_unit_scale&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;customdash_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;dash_pattern_offset&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;dash_pattern_offset_map_unit_scale&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;dash_pattern_offset_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;draw_inside_polygon&quot;/>&lt;prop v=&quot;bevel&quot; k=&quot;joinstyle&quot;/>&lt;prop v=&quot;60,60,60,255&quot; k=&quot;line_color&quot;/>&lt;prop v=&quot;solid&quot; k=&quot;line_style&quot;/>&lt;prop v=&quot;0.3&quot; k=&quot;line_width&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;line_width_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;offset&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;offset_map_unit_scale&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;offset_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;ring_filter&quot;/>&lt;prop v=&quot;0&quot; k=&quot;trim_distance_end&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;trim_distance_end_map_unit_scale&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;trim_distance_end_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;trim_distance_start&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;trim_distance_start_map_unit_scale&quot;/>&lt;prop v=&quot;MM&quot; k=&quot;trim_distance_start_unit&quot;/>&lt;prop v=&quot;0&quot; k=&quot;tweak_dash_pattern_on_corners&quot;/>&lt;prop v=&quot;0&quot; k=&quot;use_custom_dash&quot;/>&lt;prop v=&quot;3x:0,0,0,0,0,0&quot; k=&quot;width_map_unit_scale&quot;/>&lt;data_defined_properties>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;&quot; type=&quot;QString&quot; name=&quot;name&quot;/>&lt;Option name=&quot;properties&quot;/>&lt;Option value=&quot;collection&quot; type=&quot;QString&quot; name=&quot;type&quot;/>&lt;/Option>&lt;/data_defined_properties>&lt;/layer>&lt;/symbol>" type="QString" name="lineSymbol"/>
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
  <geometryOptions geometryPrecision="0" removeDuplicateNodes="0">
    <activeChecks type="StringList">
      <Option value="" type="QString"/>
    </activeChecks>
    <checkConfiguration/>
  </geometryOptions>
  <legend type="default-vector" showLabelLegend="0"/>
  <referencedLayers/>
  <fieldConfiguration>
    <field name="image" configurationFlags="None">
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
    <field name="pixel_x" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="pixel_y" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="detected_x" configurationFlags="None">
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
    <field name="detected_y" configurationFlags="None">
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
    <field name="predicted_x" configurationFlags="None">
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
    <field name="predicted_y" configurationFlags="None">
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
    <field name="offset_px" configurationFlags="None">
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
    <field name="score" configurationFlags="None">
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
    <field name="sigma_px" configurationFlags="None">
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
    <field name="scale" configurationFlags="None">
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
    <field name="angle_deg" configurationFlags="None">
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
    <field name="template" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="marker_id" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="exif_orientation" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="survey_x" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="survey_y" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="survey_z" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="projected_x" configurationFlags="None">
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
    <field name="projected_y" configurationFlags="None">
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
    <field name="local_crs" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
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
            </Option>
          </Option>
        </config>
      </editWidget>
    </field>
    <field name="reasons" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="chip" configurationFlags="None">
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
    <field name="accept" configurationFlags="None">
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
    <field name="note" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
  </fieldConfiguration>
  <aliases>
    <alias name="Frame" field="image" index="0"/>
    <alias name="GCP" field="gcp_name" index="1"/>
    <alias name="Pixel x" field="pixel_x" index="2"/>
    <alias name="Pixel y" field="pixel_y" index="3"/>
    <alias name="Detected x (px)" field="detected_x" index="4"/>
    <alias name="Detected y (px)" field="detected_y" index="5"/>
    <alias name="Predicted x (px)" field="predicted_x" index="6"/>
    <alias name="Predicted y (px)" field="predicted_y" index="7"/>
    <alias name="Offset from prediction (px)" field="offset_px" index="8"/>
    <alias name="Score" field="score" index="9"/>
    <alias name="Sigma (px)" field="sigma_px" index="10"/>
    <alias name="Scale" field="scale" index="11"/>
    <alias name="Angle (°)" field="angle_deg" index="12"/>
    <alias name="Template" field="template" index="13"/>
    <alias name="Code" field="marker_id" index="14"/>
    <alias name="EXIF orientation" field="exif_orientation" index="15"/>
    <alias name="Surveyed x" field="survey_x" index="16"/>
    <alias name="Surveyed y" field="survey_y" index="17"/>
    <alias name="Surveyed height" field="survey_z" index="18"/>
    <alias name="Easting" field="projected_x" index="19"/>
    <alias name="Northing" field="projected_y" index="20"/>
    <alias name="Local CRS" field="local_crs" index="21"/>
    <alias name="Status" field="status" index="22"/>
    <alias name="Reason" field="reason" index="23"/>
    <alias name="All reasons" field="reasons" index="24"/>
    <alias name="Chip" field="chip" index="25"/>
    <alias name="Accept as control" field="accept" index="26"/>
    <alias name="Note" field="note" index="27"/>
  </aliases>
  <defaults>
    <default expression="" applyOnUpdate="0" field="image"/>
    <default expression="" applyOnUpdate="0" field="gcp_name"/>
    <default expression="" applyOnUpdate="0" field="pixel_x"/>
    <default expression="" applyOnUpdate="0" field="pixel_y"/>
    <default expression="" applyOnUpdate="0" field="detected_x"/>
    <default expression="" applyOnUpdate="0" field="detected_y"/>
    <default expression="" applyOnUpdate="0" field="predicted_x"/>
    <default expression="" applyOnUpdate="0" field="predicted_y"/>
    <default expression="" applyOnUpdate="0" field="offset_px"/>
    <default expression="" applyOnUpdate="0" field="score"/>
    <default expression="" applyOnUpdate="0" field="sigma_px"/>
    <default expression="" applyOnUpdate="0" field="scale"/>
    <default expression="" applyOnUpdate="0" field="angle_deg"/>
    <default expression="" applyOnUpdate="0" field="template"/>
    <default expression="" applyOnUpdate="0" field="marker_id"/>
    <default expression="" applyOnUpdate="0" field="exif_orientation"/>
    <default expression="" applyOnUpdate="0" field="survey_x"/>
    <default expression="" applyOnUpdate="0" field="survey_y"/>
    <default expression="" applyOnUpdate="0" field="survey_z"/>
    <default expression="" applyOnUpdate="0" field="projected_x"/>
    <default expression="" applyOnUpdate="0" field="projected_y"/>
    <default expression="" applyOnUpdate="0" field="local_crs"/>
    <default expression="" applyOnUpdate="0" field="status"/>
    <default expression="" applyOnUpdate="0" field="reason"/>
    <default expression="" applyOnUpdate="0" field="reasons"/>
    <default expression="" applyOnUpdate="0" field="chip"/>
    <default expression="" applyOnUpdate="0" field="accept"/>
    <default expression="" applyOnUpdate="0" field="note"/>
  </defaults>
  <constraints>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="image"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="gcp_name"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="pixel_x"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="pixel_y"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="detected_x"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="detected_y"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="predicted_x"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="predicted_y"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="offset_px"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="score"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="sigma_px"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="scale"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="angle_deg"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="template"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="marker_id"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="exif_orientation"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="survey_x"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="survey_y"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="survey_z"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="projected_x"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="projected_y"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="local_crs"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="status"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="reason"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="reasons"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="chip"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="accept"/>
    <constraint unique_strength="0" notnull_strength="0" constraints="0" exp_strength="0" field="note"/>
  </constraints>
  <constraintExpressions>
    <constraint exp="" desc="" field="image"/>
    <constraint exp="" desc="" field="gcp_name"/>
    <constraint exp="" desc="" field="pixel_x"/>
    <constraint exp="" desc="" field="pixel_y"/>
    <constraint exp="" desc="" field="detected_x"/>
    <constraint exp="" desc="" field="detected_y"/>
    <constraint exp="" desc="" field="predicted_x"/>
    <constraint exp="" desc="" field="predicted_y"/>
    <constraint exp="" desc="" field="offset_px"/>
    <constraint exp="" desc="" field="score"/>
    <constraint exp="" desc="" field="sigma_px"/>
    <constraint exp="" desc="" field="scale"/>
    <constraint exp="" desc="" field="angle_deg"/>
    <constraint exp="" desc="" field="template"/>
    <constraint exp="" desc="" field="marker_id"/>
    <constraint exp="" desc="" field="exif_orientation"/>
    <constraint exp="" desc="" field="survey_x"/>
    <constraint exp="" desc="" field="survey_y"/>
    <constraint exp="" desc="" field="survey_z"/>
    <constraint exp="" desc="" field="projected_x"/>
    <constraint exp="" desc="" field="projected_y"/>
    <constraint exp="" desc="" field="local_crs"/>
    <constraint exp="" desc="" field="status"/>
    <constraint exp="" desc="" field="reason"/>
    <constraint exp="" desc="" field="reasons"/>
    <constraint exp="" desc="" field="chip"/>
    <constraint exp="" desc="" field="accept"/>
    <constraint exp="" desc="" field="note"/>
  </constraintExpressions>
  <expressionfields/>
  <attributeactions>
    <actionsetting action="from qgis.utils import iface, plugins&#xa;plugin = plugins.get(&quot;gcp_detect&quot;)&#xa;if plugin is None:&#xa;    iface.messageBar().pushWarning(&quot;GCP Detect&quot;, &quot;Enable the GCP Detect plugin to use its review panel&quot;)&#xa;else:&#xa;    plugin.open_review(&quot;[% @layer_id %]&quot;, [% $id %])&#xa;" capture="0" type="1" shortTitle="Review marker" isEnabledOnlyWhenEditable="0" notificationMessage="" name="Review this marker in the GCP review panel" icon="" id="{6c0f8d0e-3b1a-4c52-9d55-0a1b2c3d4e01}">
      <actionScope id="Canvas"/>
      <actionScope id="Feature"/>
    </actionsetting>
    <actionsetting action="from qgis.utils import iface, plugins&#xa;plugin = plugins.get(&quot;gcp_detect&quot;)&#xa;if plugin is None:&#xa;    iface.messageBar().pushWarning(&quot;GCP Detect&quot;, &quot;Enable the GCP Detect plugin to use its review panel&quot;)&#xa;else:&#xa;    plugin.open_review(&quot;[% @layer_id %]&quot;)&#xa;" capture="0" type="1" shortTitle="Review panel" isEnabledOnlyWhenEditable="0" notificationMessage="" name="Open the GCP review panel on this layer" icon="" id="{6c0f8d0e-3b1a-4c52-9d55-0a1b2c3d4e02}">
      <actionScope id="Layer"/>
    </actionsetting>
  </attributeactions>
  <attributetableconfig sortExpression="" actionWidgetStyle="dropDown" sortOrder="0">
    <columns>
      <column hidden="0" type="field" name="accept" width="-1"/>
      <column hidden="0" type="field" name="note" width="200"/>
      <column hidden="0" type="field" name="gcp_name" width="-1"/>
      <column hidden="0" type="field" name="status" width="-1"/>
      <column hidden="0" type="field" name="reason" width="240"/>
      <column hidden="0" type="field" name="score" width="-1"/>
      <column hidden="0" type="field" name="sigma_px" width="-1"/>
      <column hidden="0" type="field" name="image" width="200"/>
      <column hidden="0" type="field" name="pixel_x" width="-1"/>
      <column hidden="0" type="field" name="pixel_y" width="-1"/>
      <column hidden="0" type="field" name="detected_x" width="-1"/>
      <column hidden="0" type="field" name="detected_y" width="-1"/>
      <column hidden="0" type="field" name="predicted_x" width="-1"/>
      <column hidden="0" type="field" name="predicted_y" width="-1"/>
      <column hidden="0" type="field" name="offset_px" width="-1"/>
      <column hidden="0" type="field" name="scale" width="-1"/>
      <column hidden="0" type="field" name="angle_deg" width="-1"/>
      <column hidden="0" type="field" name="template" width="-1"/>
      <column hidden="0" type="field" name="marker_id" width="-1"/>
      <column hidden="0" type="field" name="exif_orientation" width="-1"/>
      <column hidden="0" type="field" name="survey_x" width="-1"/>
      <column hidden="0" type="field" name="survey_y" width="-1"/>
      <column hidden="0" type="field" name="survey_z" width="-1"/>
      <column hidden="0" type="field" name="projected_x" width="-1"/>
      <column hidden="0" type="field" name="projected_y" width="-1"/>
      <column hidden="0" type="field" name="local_crs" width="-1"/>
      <column hidden="0" type="field" name="reasons" width="240"/>
      <column hidden="0" type="field" name="chip" width="200"/>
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
    <attributeEditorContainer showLabel="1" groupBox="1" name="Your decision" visibilityExpression="" visibilityExpressionEnabled="0" columnCount="1">
      <attributeEditorField showLabel="1" name="accept" index="26"/>
      <attributeEditorField showLabel="1" name="note" index="27"/>
      <attributeEditorField showLabel="1" name="pixel_x" index="2"/>
      <attributeEditorField showLabel="1" name="pixel_y" index="3"/>
      <attributeEditorField showLabel="1" name="gcp_name" index="1"/>
    </attributeEditorContainer>
    <attributeEditorContainer showLabel="1" groupBox="1" name="Why it is here" visibilityExpression="" visibilityExpressionEnabled="0" columnCount="1">
      <attributeEditorField showLabel="1" name="status" index="22"/>
      <attributeEditorField showLabel="1" name="reason" index="23"/>
      <attributeEditorField showLabel="1" name="reasons" index="24"/>
    </attributeEditorContainer>
    <attributeEditorContainer showLabel="1" groupBox="1" name="Chip" visibilityExpression="" visibilityExpressionEnabled="0" columnCount="1">
      <attributeEditorField showLabel="1" name="chip" index="25"/>
    </attributeEditorContainer>
    <attributeEditorContainer showLabel="1" groupBox="1" name="Measurement" visibilityExpression="" visibilityExpressionEnabled="0" columnCount="1">
      <attributeEditorField showLabel="1" name="score" index="9"/>
      <attributeEditorField showLabel="1" name="sigma_px" index="10"/>
      <attributeEditorField showLabel="1" name="offset_px" index="8"/>
      <attributeEditorField showLabel="1" name="detected_x" index="4"/>
      <attributeEditorField showLabel="1" name="detected_y" index="5"/>
      <attributeEditorField showLabel="1" name="predicted_x" index="6"/>
      <attributeEditorField showLabel="1" name="predicted_y" index="7"/>
      <attributeEditorField showLabel="1" name="scale" index="11"/>
      <attributeEditorField showLabel="1" name="angle_deg" index="12"/>
      <attributeEditorField showLabel="1" name="template" index="13"/>
      <attributeEditorField showLabel="1" name="marker_id" index="14"/>
    </attributeEditorContainer>
    <attributeEditorContainer showLabel="1" groupBox="1" name="Position" visibilityExpression="" visibilityExpressionEnabled="0" columnCount="1">
      <attributeEditorField showLabel="1" name="image" index="0"/>
      <attributeEditorField showLabel="1" name="exif_orientation" index="15"/>
      <attributeEditorField showLabel="1" name="survey_x" index="16"/>
      <attributeEditorField showLabel="1" name="survey_y" index="17"/>
      <attributeEditorField showLabel="1" name="survey_z" index="18"/>
      <attributeEditorField showLabel="1" name="projected_x" index="19"/>
      <attributeEditorField showLabel="1" name="projected_y" index="20"/>
      <attributeEditorField showLabel="1" name="local_crs" index="21"/>
    </attributeEditorContainer>
  </attributeEditorForm>
  <editable>
    <field editable="1" name="accept"/>
    <field editable="0" name="angle_deg"/>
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
    <field name="chip" labelOnTop="1"/>
  </labelOnTop>
  <reuseLastValue/>
  <dataDefinedFieldProperties/>
  <widgets/>
  <previewExpression>coalesce("gcp_name", 'row ' || $id)</previewExpression>
  <mapTip>&lt;b>[% coalesce("gcp_name", 'no GCP name') %]&lt;/b> · [% "status" %] · [% CASE WHEN "accept" IS NULL THEN 'undecided' WHEN "accept" THEN 'accepted' ELSE 'rejected' END %]&lt;br>&lt;b>[% represent_value("reason") %]&lt;/b>&lt;br>score [% format_number("score", 3) %] · sigma [% format_number("sigma_px", 3) %] px&lt;br>[% "image" %] pixel [% format_number("pixel_x", 2) %], [% format_number("pixel_y", 2) %][% CASE WHEN "chip" IS NOT NULL THEN '&lt;br>&lt;img src="file://' || "chip" || '" width="128">' END %][% CASE WHEN "note" IS NOT NULL THEN '&lt;br>&lt;i>' || "note" || '&lt;/i>' END %]</mapTip>
  <layerGeometryType>0</layerGeometryType>
</qgis>
