<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan tiny mission: one CoyoteIII, a short location image at a site 400 m away and a long one (2 h) at a site 2 km away; with allow-partial, leaving the far survey out trades fulfilment (SAT) for safety and energy (solvable; redplan pareto efficacy axis) -->
<mission>
  <name>partial-survey</name>
  <description>one CoyoteIII, a short location image at a site 400 m away and a long one (2 h) at a site 2 km away; with allow-partial, leaving the far survey out trades fulfilment (SAT) for safety and energy (solvable; redplan pareto efficacy axis)</description>
  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#CoyoteIII</model><maxCardinality>1</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>near</id><x>400</x><y>0</y><z>0</z></location>
    <location><id>far</id><x>0</x><y>2000</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#CoyoteIII</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>near</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#LocationImageProvider</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="2">
      <spatial-requirement><location><id>far</id></location></spatial-requirement>
      <temporal-requirement><from>t4</from><to>t5</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#LocationImageProvider</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
      <lessThan lval="t3" rval="t4"/>
      <duration min="600"><from>t2</from><to>t3</to></duration>
      <duration min="7200"><from>t4</from><to>t5</to></duration>
    </temporal-constraints>
  </constraints>
</mission>
