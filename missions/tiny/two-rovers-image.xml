<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan tiny mission: a SherpaTT and a CoyoteIII; a location image is needed at two sites at the same time (solvable; functionality requirements, mutual exclusion) -->
<mission>
  <name>two-rovers-image</name>
  <description>a SherpaTT and a CoyoteIII; a location image is needed at two sites at the same time (solvable; functionality requirements, mutual exclusion)</description>
  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><maxCardinality>1</maxCardinality></resource>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#CoyoteIII</model><maxCardinality>1</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>siteA</id><x>500</x><y>0</y><z>0</z></location>
    <location><id>siteB</id><x>0</x><y>500</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>1</minCardinality></resource>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#CoyoteIII</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>siteA</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#LocationImageProvider</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="2">
      <spatial-requirement><location><id>siteB</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#LocationImageProvider</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
    </temporal-constraints>
  </constraints>
</mission>
