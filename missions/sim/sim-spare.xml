<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan failure-simulation mission (docs/simulation.md): three rovers at the depot, one image task at siteB that cannot start before 30000 s: spare rovers for re-planning -->
<mission>
  <name>sim-spare</name>
  <description>three rovers at the depot, one image task at siteB that cannot start before 30000 s: spare rovers for re-planning</description>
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
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#LocationImageProvider</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
      <duration min="30000"><from>t0</from><to>t2</to></duration>
      <duration min="3000" max="3000"><from>t2</from><to>t3</to></duration>
    </temporal-constraints>
  </constraints>
</mission>
