<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan tiny mission: three CoyoteIII, one location image at a site 400 m away; every extra rover raises SAF (redundancy) and costs energy, so safety and energy trade off (solvable; redplan pareto) -->
<mission>
  <name>redundant-survey</name>
  <description>three CoyoteIII, one location image at a site 400 m away; every extra rover raises SAF (redundancy) and costs energy, so safety and energy trade off (solvable; redplan pareto)</description>
  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#CoyoteIII</model><maxCardinality>3</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>site</id><x>400</x><y>0</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#CoyoteIII</model><minCardinality>3</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>site</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#LocationImageProvider</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
      <duration min="600" max="3600"><from>t2</from><to>t3</to></duration>
    </temporal-constraints>
  </constraints>
</mission>
