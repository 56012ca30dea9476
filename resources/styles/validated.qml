<!DOCTYPE qgis PUBLIC 'http://mrcc.com/qgis.dtd' 'SYSTEM'>
<qgis simplifyDrawingHints="1" minScale="100000000" simplifyLocal="1" version="3.22.16-Białowieża" styleCategories="AllStyleCategories" simplifyAlgorithm="0" simplifyDrawingTol="1" simplifyMaxScale="1" labelsEnabled="1" hasScaleBasedVisibilityFlag="0" maxScale="0" readOnly="0" symbologyReferenceScale="-1">
  <flags>
    <Identifiable>1</Identifiable>
    <Removable>1</Removable>
    <Searchable>1</Searchable>
    <Private>0</Private>
  </flags>
  <temporal enabled="0" limitMode="0" mode="0" endExpression="" durationField="" startField="" startExpression="" accumulate="0" endField="" durationUnit="min" fixedDuration="0">
    <fixedRange>
      <start></start>
      <end></end>
    </fixedRange>
  </temporal>
  <renderer-v2 forceraster="0" type="singleSymbol" referencescale="-1" symbollevels="0" enableorderby="0">
    <symbols>
      <symbol force_rhr="0" alpha="1" clip_to_extent="1" type="marker" name="0">
        <data_defined_properties>
          <Option type="Map">
            <Option value="" type="QString" name="name"/>
            <Option name="properties"/>
            <Option value="collection" type="QString" name="type"/>
          </Option>
        </data_defined_properties>
        <layer enabled="1" locked="0" pass="0" class="SimpleMarker">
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
          <prop k="angle" v="0"/>
          <prop k="cap_style" v="square"/>
          <prop k="color" v="0,0,0,0"/>
          <prop k="horizontal_anchor_point" v="1"/>
          <prop k="joinstyle" v="bevel"/>
          <prop k="name" v="circle"/>
          <prop k="offset" v="0,0"/>
          <prop k="offset_map_unit_scale" v="3x:0,0,0,0,0,0"/>
          <prop k="offset_unit" v="MM"/>
          <prop k="outline_color" v="26,150,65,255"/>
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
              <Option value="" type="QString" name="name"/>
              <Option name="properties"/>
              <Option value="collection" type="QString" name="type"/>
            </Option>
          </data_defined_properties>
        </layer>
        <layer enabled="1" locked="0" pass="0" class="SimpleMarker">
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
          <prop k="angle" v="0"/>
          <prop k="cap_style" v="square"/>
          <prop k="color" v="26,150,65,255"/>
          <prop k="horizontal_anchor_point" v="1"/>
          <prop k="joinstyle" v="bevel"/>
          <prop k="name" v="cross"/>
          <prop k="offset" v="0,0"/>
          <prop k="offset_map_unit_scale" v="3x:0,0,0,0,0,0"/>
          <prop k="offset_unit" v="MM"/>
          <prop k="outline_color" v="26,150,65,255"/>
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
      <text-style legendString="Aa" fontWeight="50" useSubstitutions="0" fontSizeMapUnitScale="3x:0,0,0,0,0,0" textColor="26,150,65,255" namedStyle="" fontSize="9" fontFamily="DejaVu LGC Sans" fontLetterSpacing="0" blendMode="0" textOrientation="horizontal" multilineHeight="1" fontStrikeout="0" previewBkgrdColor="255,255,255,255" fontWordSpacing="0" capitalization="0" fontUnderline="0" isExpression="1" allowHtml="0" textOpacity="1" fontSizeUnit="Point" fieldName="coalesce(&quot;gcp_name&quot;, format_number(&quot;score&quot;, 3))" fontKerning="1" fontItalic="0">
        <families/>
        <text-buffer bufferNoFill="1" bufferBlendMode="0" bufferSize="0.80000000000000004" bufferColor="255,255,255,255" bufferDraw="1" bufferSizeMapUnitScale="3x:0,0,0,0,0,0" bufferOpacity="1" bufferSizeUnits="MM" bufferJoinStyle="128"/>
        <text-mask maskEnabled="0" maskSizeMapUnitScale="3x:0,0,0,0,0,0" maskJoinStyle="128" maskedSymbolLayers="" maskSizeUnits="MM" maskSize="1.5" maskOpacity="1" maskType="0"/>
        <background shapeSVGFile="" shapeRotation="0" shapeRadiiUnit="MM" shapeRadiiX="0" shapeFillColor="255,255,255,255" shapeOffsetMapUnitScale="3x:0,0,0,0,0,0" shapeBorderWidthUnit="MM" shapeJoinStyle="64" shapeSizeType="0" shapeRadiiY="0" shapeOffsetX="0" shapeSizeX="0" shapeRadiiMapUnitScale="3x:0,0,0,0,0,0" shapeBorderWidth="0" shapeOpacity="1" shapeSizeMapUnitScale="3x:0,0,0,0,0,0" shapeType="0" shapeBorderWidthMapUnitScale="3x:0,0,0,0,0,0" shapeSizeUnit="MM" shapeDraw="0" shapeRotationType="0" shapeBorderColor="128,128,128,255" shapeBlendMode="0" shapeOffsetY="0" shapeOffsetUnit="MM" shapeSizeY="0">
          <symbol force_rhr="0" alpha="1" clip_to_extent="1" type="fill" name="fillSymbol">
            <data_defined_properties>
              <Option type="Map">
                <Option value="" type="QString" name="name"/>
                <Option name="properties"/>
                <Option value="collection" type="QString" name="type"/>
              </Option>
            </data_defined_properties>
            <layer enabled="1" locked="0" pass="0" class="SimpleFill">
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
                  <Option value="" type="QString" name="name"/>
                  <Option name="properties"/>
                  <Option value="collection" type="QString" name="type"/>
                </Option>
              </data_defined_properties>
            </layer>
          </symbol>
        </background>
        <shadow shadowOpacity="0.69999999999999996" shadowOffsetDist="1" shadowRadiusUnit="MM" shadowRadiusMapUnitScale="3x:0,0,0,0,0,0" shadowRadiusAlphaOnly="0" shadowDraw="0" shadowOffsetMapUnitScale="3x:0,0,0,0,0,0" shadowScale="100" shadowUnder="0" shadowOffsetGlobal="1" shadowOffsetUnit="MM" shadowOffsetAngle="135" shadowRadius="1.5" shadowBlendMode="6" shadowColor="0,0,0,255"/>
        <dd_properties>
          <Option type="Map">
            <Option value="" type="QString" name="name"/>
            <Option name="properties"/>
            <Option value="collection" type="QString" name="type"/>
          </Option>
        </dd_properties>
        <substitutions/>
      </text-style>
      <text-format addDirectionSymbol="0" formatNumbers="0" decimals="3" leftDirectionSymbol="&lt;" plussign="0" useMaxLineLengthForAutoWrap="1" rightDirectionSymbol=">" reverseDirectionSymbol="0" placeDirectionSymbol="0" wrapChar="" multilineAlign="3" autoWrapLength="0"/>
      <placement offsetUnits="MM" geometryGenerator="" polygonPlacementFlags="2" priority="5" fitInPolygonOnly="0" distUnits="MM" yOffset="0" overrunDistance="0" lineAnchorType="0" rotationUnit="AngleDegrees" quadOffset="4" lineAnchorPercent="0.5" maxCurvedCharAngleIn="25" lineAnchorClipping="0" xOffset="0" geometryGeneratorType="PointGeometry" maxCurvedCharAngleOut="-25" repeatDistance="0" overrunDistanceUnit="MM" predefinedPositionOrder="TR,TL,BR,BL,R,L,TSR,BSR" centroidWhole="0" repeatDistanceUnits="MM" layerType="UnknownGeometry" offsetType="0" geometryGeneratorEnabled="0" centroidInside="0" overrunDistanceMapUnitScale="3x:0,0,0,0,0,0" placement="0" rotationAngle="0" repeatDistanceMapUnitScale="3x:0,0,0,0,0,0" distMapUnitScale="3x:0,0,0,0,0,0" preserveRotation="1" placementFlags="10" dist="0" labelOffsetMapUnitScale="3x:0,0,0,0,0,0"/>
      <rendering obstacle="1" drawLabels="1" maxNumLabels="2000" displayAll="0" scaleVisibility="0" zIndex="0" scaleMin="0" labelPerPart="0" unplacedVisibility="0" fontMinPixelSize="0" obstacleFactor="1" scaleMax="0" limitNumLabels="0" mergeLines="0" obstacleType="1" fontMaxPixelSize="10000" minFeatureSize="0" fontLimitPixelSize="0" upsidedownLabels="0"/>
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
          <Option value="&lt;symbol force_rhr=&quot;0&quot; alpha=&quot;1&quot; clip_to_extent=&quot;1&quot; type=&quot;line&quot; name=&quot;symbol&quot;>&lt;data_defined_properties>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;&quot; type=&quot;QString&quot; name=&quot;name&quot;/>&lt;Option name=&quot;properties&quot;/>&lt;Option value=&quot;collection&quot; type=&quot;QString&quot; name=&quot;type&quot;/>&lt;/Option>&lt;/data_defined_properties>&lt;layer enabled=&quot;1&quot; locked=&quot;0&quot; pass=&quot;0&quot; class=&quot;SimpleLine&quot;>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;align_dash_pattern&quot;/>&lt;Option value=&quot;square&quot; type=&quot;QString&quot; name=&quot;capstyle&quot;/>&lt;Option value=&quot;5;2&quot; type=&quot;QString&quot; name=&quot;customdash&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;customdash_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;customdash_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;dash_pattern_offset&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;dash_pattern_offset_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;dash_pattern_offset_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;draw_inside_polygon&quot;/>&lt;Option value=&quot;bevel&quot; type=&quot;QString&quot; name=&quot;joinstyle&quot;/>&lt;Option value=&quot;60,60,60,255&quot; type=&quot;QString&quot; name=&quot;line_color&quot;/>&lt;Option value=&quot;solid&quot; type=&quot;QString&quot; name=&quot;line_style&quot;/>&lt;Option value=&quot;0.3&quot; type=&quot;QString&quot; name=&quot;line_width&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;line_width_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;offset&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;offset_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;offset_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;ring_filter&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;trim_distance_end&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;trim_distance_end_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;trim_distance_end_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;trim_distance_start&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;trim_distance_start_map_unit_scale&quot;/>&lt;Option value=&quot;MM&quot; type=&quot;QString&quot; name=&quot;trim_distance_start_unit&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;tweak_dash_pattern_on_corners&quot;/>&lt;Option value=&quot;0&quot; type=&quot;QString&quot; name=&quot;use_custom_dash&quot;/>&lt;Option value=&quot;3x:0,0,0,0,0,0&quot; type=&quot;QString&quot; name=&quot;width_map_unit_scale&quot;/>&lt;/Option>&lt;prop k=&quot;align_dash_pattern&quot; v=&quot;0&quot;/>&lt;prop k=&quot;capstyle&quot; v=&quot;square&quot;/>&lt;prop k=&quot;customdash&quot; v=&quot;5;2&quot;/>&lt;prop k=&quot;customdash_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;prop k=&quot;customdash_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;dash_pattern_offset&quot; v=&quot;0&quot;/>&lt;prop k=&quot;dash_pattern_offset_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;prop k=&quot;dash_pattern_offset_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;draw_inside_polygon&quot; v=&quot;0&quot;/>&lt;prop k=&quot;joinstyle&quot; v=&quot;bevel&quot;/>&lt;prop k=&quot;line_color&quot; v=&quot;60,60,60,255&quot;/>&lt;prop k=&quot;line_style&quot; v=&quot;solid&quot;/>&lt;prop k=&quot;line_width&quot; v=&quot;0.3&quot;/>&lt;prop k=&quot;line_width_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;offset&quot; v=&quot;0&quot;/>&lt;prop k=&quot;offset_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;prop k=&quot;offset_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;ring_filter&quot; v=&quot;0&quot;/>&lt;prop k=&quot;trim_distance_end&quot; v=&quot;0&quot;/>&lt;prop k=&quot;trim_distance_end_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;prop k=&quot;trim_distance_end_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;trim_distance_start&quot; v=&quot;0&quot;/>&lt;prop k=&quot;trim_distance_start_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;prop k=&quot;trim_distance_start_unit&quot; v=&quot;MM&quot;/>&lt;prop k=&quot;tweak_dash_pattern_on_corners&quot; v=&quot;0&quot;/>&lt;prop k=&quot;use_custom_dash&quot; v=&quot;0&quot;/>&lt;prop k=&quot;width_map_unit_scale&quot; v=&quot;3x:0,0,0,0,0,0&quot;/>&lt;data_defined_properties>&lt;Option type=&quot;Map&quot;>&lt;Option value=&quot;&quot; type=&quot;QString&quot; name=&quot;name&quot;/>&lt;Option name=&quot;properties&quot;/>&lt;Option value=&quot;collection&quot; type=&quot;QString&quot; name=&quot;type&quot;/>&lt;/Option>&lt;/data_defined_properties>&lt;/layer>&lt;/symbol>" type="QString" name="lineSymbol"/>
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
    <field name="file" configurationFlags="None">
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
    <field name="projected_x" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="projected_y" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="lon" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="lat" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="score" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="scale" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="angle_deg" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="sigma_px" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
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
    <field name="residual_m" configurationFlags="None">
      <editWidget type="">
        <config>
          <Option/>
        </config>
      </editWidget>
    </field>
    <field name="dz_m" configurationFlags="None">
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
    <alias index="0" field="file" name=""/>
    <alias index="1" field="pixel_x" name=""/>
    <alias index="2" field="pixel_y" name=""/>
    <alias index="3" field="projected_x" name=""/>
    <alias index="4" field="projected_y" name=""/>
    <alias index="5" field="lon" name=""/>
    <alias index="6" field="lat" name=""/>
    <alias index="7" field="score" name=""/>
    <alias index="8" field="scale" name=""/>
    <alias index="9" field="angle_deg" name=""/>
    <alias index="10" field="sigma_px" name=""/>
    <alias index="11" field="template" name=""/>
    <alias index="12" field="source_crs" name=""/>
    <alias index="13" field="target_crs" name=""/>
    <alias index="14" field="gcp_name" name=""/>
    <alias index="15" field="survey_x" name=""/>
    <alias index="16" field="survey_y" name=""/>
    <alias index="17" field="survey_z" name=""/>
    <alias index="18" field="residual_m" name=""/>
    <alias index="19" field="dz_m" name=""/>
    <alias index="20" field="status" name=""/>
    <alias index="21" field="reason" name=""/>
    <alias index="22" field="accept" name=""/>
    <alias index="23" field="note" name=""/>
  </aliases>
  <defaults>
    <default expression="" applyOnUpdate="0" field="file"/>
    <default expression="" applyOnUpdate="0" field="pixel_x"/>
    <default expression="" applyOnUpdate="0" field="pixel_y"/>
    <default expression="" applyOnUpdate="0" field="projected_x"/>
    <default expression="" applyOnUpdate="0" field="projected_y"/>
    <default expression="" applyOnUpdate="0" field="lon"/>
    <default expression="" applyOnUpdate="0" field="lat"/>
    <default expression="" applyOnUpdate="0" field="score"/>
    <default expression="" applyOnUpdate="0" field="scale"/>
    <default expression="" applyOnUpdate="0" field="angle_deg"/>
    <default expression="" applyOnUpdate="0" field="sigma_px"/>
    <default expression="" applyOnUpdate="0" field="template"/>
    <default expression="" applyOnUpdate="0" field="source_crs"/>
    <default expression="" applyOnUpdate="0" field="target_crs"/>
    <default expression="" applyOnUpdate="0" field="gcp_name"/>
    <default expression="" applyOnUpdate="0" field="survey_x"/>
    <default expression="" applyOnUpdate="0" field="survey_y"/>
    <default expression="" applyOnUpdate="0" field="survey_z"/>
    <default expression="" applyOnUpdate="0" field="residual_m"/>
    <default expression="" applyOnUpdate="0" field="dz_m"/>
    <default expression="" applyOnUpdate="0" field="status"/>
    <default expression="" applyOnUpdate="0" field="reason"/>
    <default expression="" applyOnUpdate="0" field="accept"/>
    <default expression="" applyOnUpdate="0" field="note"/>
  </defaults>
  <constraints>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="file"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="pixel_x"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="pixel_y"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="projected_x"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="projected_y"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="lon"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="lat"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="score"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="scale"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="angle_deg"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="sigma_px"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="template"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="source_crs"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="target_crs"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="gcp_name"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="survey_x"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="survey_y"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="survey_z"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="residual_m"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="dz_m"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="status"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="reason"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="accept"/>
    <constraint notnull_strength="0" constraints="0" unique_strength="0" exp_strength="0" field="note"/>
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
    <constraint exp="" desc="" field="dz_m"/>
    <constraint exp="" desc="" field="status"/>
    <constraint exp="" desc="" field="reason"/>
    <constraint exp="" desc="" field="accept"/>
    <constraint exp="" desc="" field="note"/>
  </constraintExpressions>
  <expressionfields/>
  <attributeactions>
    <actionsetting isEnabledOnlyWhenEditable="0" id="{6c0f8d0e-3b1a-4c52-9d55-0a1b2c3d4e01}" icon="" capture="0" action="from qgis.utils import iface, plugins&#xa;plugin = plugins.get(&quot;gcp_detect&quot;)&#xa;if plugin is None:&#xa;    iface.messageBar().pushWarning(&quot;GCP Detect&quot;, &quot;Enable the GCP Detect plugin to use its review panel&quot;)&#xa;else:&#xa;    plugin.open_review(&quot;[% @layer_id %]&quot;, [% $id %])&#xa;" type="1" shortTitle="Review marker" notificationMessage="" name="Review this marker in the GCP review panel">
      <actionScope id="Feature"/>
      <actionScope id="Canvas"/>
    </actionsetting>
    <actionsetting isEnabledOnlyWhenEditable="0" id="{6c0f8d0e-3b1a-4c52-9d55-0a1b2c3d4e02}" icon="" capture="0" action="from qgis.utils import iface, plugins&#xa;plugin = plugins.get(&quot;gcp_detect&quot;)&#xa;if plugin is None:&#xa;    iface.messageBar().pushWarning(&quot;GCP Detect&quot;, &quot;Enable the GCP Detect plugin to use its review panel&quot;)&#xa;else:&#xa;    plugin.open_review(&quot;[% @layer_id %]&quot;)&#xa;" type="1" shortTitle="Review panel" notificationMessage="" name="Open the GCP review panel on this layer">
      <actionScope id="Layer"/>
    </actionsetting>
  </attributeactions>
  <attributetableconfig sortOrder="0" sortExpression="" actionWidgetStyle="dropDown">
    <columns>
      <column hidden="0" width="-1" type="field" name="accept"/>
      <column hidden="0" width="200" type="field" name="note"/>
      <column hidden="0" width="-1" type="field" name="gcp_name"/>
      <column hidden="0" width="-1" type="field" name="status"/>
      <column hidden="0" width="240" type="field" name="reason"/>
      <column hidden="0" width="-1" type="field" name="score"/>
      <column hidden="0" width="-1" type="field" name="sigma_px"/>
      <column hidden="0" width="-1" type="field" name="residual_m"/>
      <column hidden="0" width="200" type="field" name="file"/>
      <column hidden="0" width="-1" type="field" name="pixel_x"/>
      <column hidden="0" width="-1" type="field" name="pixel_y"/>
      <column hidden="0" width="-1" type="field" name="projected_x"/>
      <column hidden="0" width="-1" type="field" name="projected_y"/>
      <column hidden="0" width="-1" type="field" name="lon"/>
      <column hidden="0" width="-1" type="field" name="lat"/>
      <column hidden="0" width="-1" type="field" name="scale"/>
      <column hidden="0" width="-1" type="field" name="angle_deg"/>
      <column hidden="0" width="-1" type="field" name="template"/>
      <column hidden="0" width="-1" type="field" name="source_crs"/>
      <column hidden="0" width="-1" type="field" name="target_crs"/>
      <column hidden="0" width="-1" type="field" name="survey_x"/>
      <column hidden="0" width="-1" type="field" name="survey_y"/>
      <column hidden="0" width="-1" type="field" name="survey_z"/>
      <column hidden="0" width="-1" type="field" name="dz_m"/>
      <column hidden="1" width="-1" type="actions"/>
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
    <attributeEditorContainer showLabel="1" visibilityExpressionEnabled="0" visibilityExpression="" groupBox="1" columnCount="1" name="Your decision">
      <attributeEditorField showLabel="1" index="22" name="accept"/>
      <attributeEditorField showLabel="1" index="23" name="note"/>
    </attributeEditorContainer>
    <attributeEditorContainer showLabel="1" visibilityExpressionEnabled="0" visibilityExpression="" groupBox="1" columnCount="1" name="Why it is here">
      <attributeEditorField showLabel="1" index="20" name="status"/>
      <attributeEditorField showLabel="1" index="21" name="reason"/>
      <attributeEditorField showLabel="1" index="14" name="gcp_name"/>
    </attributeEditorContainer>
    <attributeEditorContainer showLabel="1" visibilityExpressionEnabled="0" visibilityExpression="" groupBox="1" columnCount="1" name="Measurement">
      <attributeEditorField showLabel="1" index="7" name="score"/>
      <attributeEditorField showLabel="1" index="10" name="sigma_px"/>
      <attributeEditorField showLabel="1" index="18" name="residual_m"/>
      <attributeEditorField showLabel="1" index="19" name="dz_m"/>
      <attributeEditorField showLabel="1" index="8" name="scale"/>
      <attributeEditorField showLabel="1" index="9" name="angle_deg"/>
      <attributeEditorField showLabel="1" index="11" name="template"/>
    </attributeEditorContainer>
    <attributeEditorContainer showLabel="1" visibilityExpressionEnabled="0" visibilityExpression="" groupBox="1" columnCount="1" name="Position">
      <attributeEditorField showLabel="1" index="0" name="file"/>
      <attributeEditorField showLabel="1" index="1" name="pixel_x"/>
      <attributeEditorField showLabel="1" index="2" name="pixel_y"/>
      <attributeEditorField showLabel="1" index="3" name="projected_x"/>
      <attributeEditorField showLabel="1" index="4" name="projected_y"/>
      <attributeEditorField showLabel="1" index="5" name="lon"/>
      <attributeEditorField showLabel="1" index="6" name="lat"/>
      <attributeEditorField showLabel="1" index="15" name="survey_x"/>
      <attributeEditorField showLabel="1" index="16" name="survey_y"/>
      <attributeEditorField showLabel="1" index="17" name="survey_z"/>
      <attributeEditorField showLabel="1" index="12" name="source_crs"/>
      <attributeEditorField showLabel="1" index="13" name="target_crs"/>
    </attributeEditorContainer>
  </attributeEditorForm>
  <editable>
    <field editable="1" name="accept"/>
    <field editable="0" name="angle_deg"/>
    <field editable="0" name="dz_m"/>
    <field editable="0" name="file"/>
    <field editable="0" name="gcp_name"/>
    <field editable="0" name="lat"/>
    <field editable="0" name="lon"/>
    <field editable="1" name="note"/>
    <field editable="0" name="pixel_x"/>
    <field editable="0" name="pixel_y"/>
    <field editable="0" name="projected_x"/>
    <field editable="0" name="projected_y"/>
    <field editable="0" name="reason"/>
    <field editable="0" name="residual_m"/>
    <field editable="0" name="scale"/>
    <field editable="0" name="score"/>
    <field editable="0" name="sigma_px"/>
    <field editable="0" name="source_crs"/>
    <field editable="0" name="status"/>
    <field editable="0" name="survey_x"/>
    <field editable="0" name="survey_y"/>
    <field editable="0" name="survey_z"/>
    <field editable="0" name="target_crs"/>
    <field editable="0" name="template"/>
  </editable>
  <labelOnTop/>
  <reuseLastValue/>
  <dataDefinedFieldProperties/>
  <widgets/>
  <previewExpression>coalesce("gcp_name", 'row ' || $id)</previewExpression>
  <mapTip>&lt;b>[% coalesce("gcp_name", 'no GCP name') %]&lt;/b> · [% "status" %] · [% CASE WHEN "accept" IS NULL THEN 'undecided' WHEN "accept" THEN 'accepted' ELSE 'rejected' END %]&lt;br>&lt;b>[% represent_value("reason") %]&lt;/b>&lt;br>score [% format_number("score", 3) %] · sigma [% format_number("sigma_px", 3) %] px[% CASE WHEN "residual_m" IS NOT NULL THEN ' · residual ' || format_number("residual_m", 3) || ' m' END %][% CASE WHEN "note" IS NOT NULL THEN '&lt;br>&lt;i>' || "note" || '&lt;/i>' END %]</mapTip>
  <layerGeometryType>0</layerGeometryType>
</qgis>
