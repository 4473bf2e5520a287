<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan benchmark mission (bench_flow_search): thirteen Payloads must reach the site, the only carrier (CoyoteIII, capacity 4) must ferry them in four trips over seven free layers; the payloads' positions between the requirements are free, so carrying is decided by the routes -->
<mission>
  <name>flow-search-ferry-four-trips</name>
  <description>thirteen Payloads, one CoyoteIII of capacity 4, four trips needed (solvable)</description>
  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#CoyoteIII</model><maxCardinality>1</maxCardinality></resource>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><maxCardinality>13</maxCardinality></resource>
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
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#CoyoteIII</model><minCardinality>1</minCardinality></resource>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><minCardinality>13</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>site</id></location></spatial-requirement>
      <temporal-requirement><from>t8</from><to>t9</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><minCardinality>13</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
      <lessThan lval="t2" rval="t3"/>
      <lessThan lval="t3" rval="t4"/>
      <lessThan lval="t4" rval="t5"/>
      <lessThan lval="t5" rval="t6"/>
      <lessThan lval="t6" rval="t7"/>
      <lessThan lval="t7" rval="t8"/>
    </temporal-constraints>
  </constraints>
</mission>
