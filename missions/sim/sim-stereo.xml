<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan failure-simulation mission (docs/simulation.md): three rovers, one stereo image task of 10000 s at siteB: solved with psi-mobile 0 (one rover) and 2 (two rovers, n/r = 2) -->
<mission>
  <name>sim-stereo</name>
  <description>three rovers, one stereo image task of 10000 s at siteB: solved with psi-mobile 0 (one rover) and 2 (two rovers, n/r = 2)</description>
  <organization_model>sim-rovers.toml</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Rover</model><maxCardinality>3</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>siteB</id><x>1000</x><y>1000</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Rover</model><minCardinality>3</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>siteB</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#StereoImageProvider</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
      <duration min="10000" max="10000"><from>t2</from><to>t3</to></duration>
    </temporal-constraints>
  </constraints>
</mission>
