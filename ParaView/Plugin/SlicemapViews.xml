<ServerManagerConfiguration>
  <!-- SPDX-FileCopyrightText: Copyright (c) 2026 the Slicemap developers -->
  <!-- SPDX-License-Identifier: BSD-3-Clause -->
  <ProxyGroup name="views">
    <RenderViewProxy name="SlicemapRenderView" class="vtkSlicemapRenderView"
        label="Render View (Slicemap)"
        processes="client|renderserver|dataserver"
        base_proxygroup="views" base_proxyname="RenderView">
      <Documentation short_help="A render view with Slicemap's shadows and refraction.">
        ParaView's render view with Slicemap's render passes: transmittance
        shadows (light attenuated by the blockers a slicemap counts between
        the light and each point: foliage, hair, translucent parts), stencil
        shadow volumes culled and clamped with a slicemap of the receivers,
        and refraction with absorption through closed translucent surfaces.
        Every visible surface display casts (or those in ShadowCasters);
        translucent closed ones refract when Refraction is on (or those in
        RefractiveRepresentations). In parallel each rank shades its own
        pieces: a shadow falls on the rank that holds its caster.
      </Documentation>

      <IntVectorProperty name="ShadowMode" command="SetShadowMode"
          number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None" />
          <Entry value="1" text="Transmittance" />
          <Entry value="2" text="Shadow Volumes" />
        </EnumerationDomain>
        <Documentation>
          Transmittance: each light attenuated by the blockers between it and
          the point (their opacities, or Beer-Lambert through watertight
          casters). Shadow Volumes: hard shadows of closed opaque casters from
          one directional light.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShadowLight" command="SetShadowLight"
          number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Light Kit Key Light" />
          <Entry value="1" text="Additional Lights" />
          <Entry value="2" text="All Lights" />
        </EnumerationDomain>
        <Documentation>
          The lights that cast: the light kit's key light (none when the
          light kit is off), the lights added in the Lights panel, or all but
          the headlight. Transmittance takes up to 4, shadow volumes the
          first directional one.
        </Documentation>
      </IntVectorProperty>
      <ProxyProperty name="ShadowCasters" command="AddShadowCaster"
          clean_command="RemoveAllShadowCasters" repeatable="1"
          panel_visibility="never">
        <Documentation>
          The representations that cast shadows; none (default): every
          visible surface display.
        </Documentation>
      </ProxyProperty>

      <IntVectorProperty name="TransmittanceResolution" command="SetTransmittanceResolution"
          number_of_elements="1" default_values="1024">
        <IntRangeDomain name="range" min="16" max="8192" />
        <Documentation>Columns along each side of a light's slicemap.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TransmittanceSlices" command="SetTransmittanceSlices"
          number_of_elements="1" default_values="256">
        <IntRangeDomain name="range" min="1" max="16384" />
        <Documentation>Slices along each light's rays over the casters' depth.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TransmittanceAttenuation"
          command="SetTransmittanceAttenuationMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Opacity" />
          <Entry value="1" text="Extinction" />
        </EnumerationDomain>
        <Documentation>
          Opacity: each blocker attenuates by its display's opacity.
          Extinction: exp(-coefficient x length inside watertight casters).
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BlockerOpacity" command="SetTransmittanceBlockerOpacity"
          number_of_elements="1" default_values="-1">
        <DoubleRangeDomain name="range" min="-1" max="1" />
        <Documentation>
          Opacity of every blocker (Opacity attenuation); negative: each
          display's own.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ExtinctionCoefficient" command="SetTransmittanceExtinction"
          number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Extinction per world unit (Extinction attenuation).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShadowBias" command="SetTransmittanceBias"
          number_of_elements="1" default_values="1.5" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1024" />
        <Documentation>Slices a point ignores before its own, against self-shadowing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ShadowLineWidth" command="SetTransmittanceLineWidth"
          number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>
          Width in world units of the ribbons lines (hair, grass) cast as; 0:
          lines cast no shadow.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ShadowFilterRadius" command="SetTransmittanceFilterRadius"
          number_of_elements="1" default_values="1" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="3" />
        <Documentation>Columns averaged around a point (1: bilinear, 0: nearest).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AdaptiveSlices" command="SetTransmittanceAdaptiveSlices"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>Each column's slices fitted to its own casters.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ShadowVolumeCulling" command="SetShadowVolumeCulling"
          number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Skip the volumes of casters whose shadow falls on no receiver.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShadowVolumeClamping" command="SetShadowVolumeClamping"
          number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Clamp each volume to the receivers' depth range under its caster.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShadowVolumeResolution" command="SetShadowVolumeResolution"
          number_of_elements="1" default_values="256" panel_visibility="advanced">
        <IntRangeDomain name="range" min="8" max="4096" />
        <Documentation>Columns along each side of the receivers' slicemap.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ShadowVolumeSlices" command="SetShadowVolumeSlices"
          number_of_elements="1" default_values="64" panel_visibility="advanced">
        <IntRangeDomain name="range" min="4" max="1024" />
        <Documentation>Slices of the receivers' slicemap along the light.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ShadowFactor" command="SetShadowFactor"
          number_of_elements="1" default_values="0.4">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>What a shadowed pixel's color is multiplied by.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="Refraction" command="SetRefraction"
          number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Refract and absorb through the refractive representations (closed
          surfaces): those in RefractiveRepresentations, or every translucent
          surface display (opacity below 1).
        </Documentation>
      </IntVectorProperty>
      <ProxyProperty name="RefractiveRepresentations" command="AddRefractiveRepresentation"
          clean_command="RemoveAllRefractiveRepresentations" repeatable="1"
          panel_visibility="never">
        <Documentation>
          The representations that refract; none (default): every visible
          translucent surface display.
        </Documentation>
      </ProxyProperty>
      <DoubleVectorProperty name="IndexOfRefraction" command="SetIndexOfRefraction"
          number_of_elements="1" default_values="1.33">
        <DoubleRangeDomain name="range" min="1" max="4" />
        <Documentation>Against the surrounding medium (1: absorption only).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Absorption" command="SetAbsorption"
          number_of_elements="3" default_values="0.5 1.5 3.0">
        <DoubleRangeDomain name="range" min="0 0 0" />
        <Documentation>Beer-Lambert absorption per world unit, per color channel.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RefractionSurfaceColor" command="SetRefractionSurfaceColor"
          number_of_elements="3" default_values="1 1 1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0 0 0" max="1 1 1" />
        <Documentation>Color the Fresnel reflection mixes in.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RefractionSlices" command="SetRefractionSlices"
          number_of_elements="1" default_values="512" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1048576" />
        <Documentation>Slices over the refractive surfaces' depth range.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfShadowingLights" command="GetNumberOfShadowingLights"
          information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>Lights that cast shadows in the last render (this rank's).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfOpacityGroups" command="GetNumberOfOpacityGroups"
          information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>
          The casters' opacity groups in the last transmittance render: displays of
          like opacity share one (up to 4, the closest merged), each a slicemap a light.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfShadowCasters" command="GetNumberOfShadowCasters"
          information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>Displays that cast shadows in the last render.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfRefractiveActors" command="GetNumberOfRefractiveActors"
          information_only="1">
        <SimpleIntInformationHelper />
        <Documentation>Displays that refracted in the last render.</Documentation>
      </IntVectorProperty>

      <PropertyGroup label="Slicemap Shadows">
        <Property name="ShadowMode" />
        <Property name="ShadowLight" />
      </PropertyGroup>
      <PropertyGroup label="Slicemap Transmittance">
        <Property name="TransmittanceResolution" />
        <Property name="TransmittanceSlices" />
        <Property name="TransmittanceAttenuation" />
        <Property name="BlockerOpacity" />
        <Property name="ExtinctionCoefficient" />
        <Property name="ShadowLineWidth" />
        <Property name="ShadowBias" />
        <Property name="ShadowFilterRadius" />
        <Property name="AdaptiveSlices" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
              property="ShadowMode" value="1" />
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Slicemap Shadow Volumes">
        <Property name="ShadowVolumeCulling" />
        <Property name="ShadowVolumeClamping" />
        <Property name="ShadowFactor" />
        <Property name="ShadowVolumeResolution" />
        <Property name="ShadowVolumeSlices" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
              property="ShadowMode" value="2" />
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Slicemap Refraction">
        <Property name="Refraction" />
        <Property name="IndexOfRefraction" />
        <Property name="Absorption" />
        <Property name="RefractionSurfaceColor" />
        <Property name="RefractionSlices" />
      </PropertyGroup>
    </RenderViewProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
