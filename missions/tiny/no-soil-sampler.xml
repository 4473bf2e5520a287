<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan tiny mission: a soil sample is asked for at a site, but neither the SherpaTT nor the Payload carries a soil sampler (infeasible before search: no composition provides SoilSamplingProvider) -->
<mission>
  <name>no-soil-sampler</name>
  <description>a soil sample is asked for at a site, but neither the SherpaTT nor the Payload carries a soil sampler (infeasible before search: no composition provides SoilSamplingProvider)</description>
  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><maxCardinality>1</maxCardinality></resource>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><maxCardinality>1</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>site</id><x>1000</x><y>0</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>1</minCardinality></resource>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>site</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SoilSamplingProvider</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
    </temporal-constraints>
  </constraints>
</mission>
