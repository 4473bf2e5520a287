# SPDX-License-Identifier: BSD-3-Clause
# Regenerates the invalid-mission corpus: one small file per defect, each with the header
# `<!-- expect-error: line N: message -->` that test/cp/temporal/invalid_missions_test.cpp asserts.
# The line is where the defect sits (marked @@ below). Run: python3 missions/invalid/generate.py
import os
S='http://www.rock-robotics.org/2014/01/om-schema#'
OUT=os.path.dirname(os.path.abspath(__file__))
def pool(t,c): return f'    <resource><model>{S}{t}</model><maxCardinality>{c}</maxCardinality></resource>'
def loc(n,x,y): return f'    <location><id>{n}</id><x>{x}</x><y>{y}</y><z>0</z></location>'
def req(i,l,f,t,items,mark_res=None,mark_loc=False,mark_req=False,noto=False):
    L=[('@@' if mark_req else '')+f'    <requirement id="{i}">',
       ('@@' if mark_loc else '')+f'      <spatial-requirement><location><id>{l}</id></location></spatial-requirement>',
       f'      <temporal-requirement><from>{f}</from>'+('' if noto else f'<to>{t}</to>')+'</temporal-requirement>',
       '      <resource-requirement>']
    for k,(m,mn,*mx) in enumerate(items):
        extra=f'<maxCardinality>{mx[0]}</maxCardinality>' if mx else ''
        L.append(('@@' if mark_res==k else '')+f'        <resource><model>{S}{m}</model><minCardinality>{mn}</minCardinality>{extra}</resource>')
    L+=['      </resource-requirement>','    </requirement>']
    return '\n'.join(L)
BASE_POOL=[pool('SherpaTT',1),pool('Payload',2)]
BASE_LOCS=[loc('depot',0,0),loc('site',500,0)]
def base_reqs(**kw):
    return [req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'site','t2','t3',[('Payload',1)],**kw)]
def mission(name, desc, msg, pool_=None, locs=None, reqs=None, temporal=None, model=None, overrides=None, raw=None):
    pool_=BASE_POOL if pool_ is None else pool_
    locs=BASE_LOCS if locs is None else locs
    reqs=base_reqs() if reqs is None else reqs
    temporal=['      <lessThan lval="t1" rval="t2"/>'] if temporal is None else temporal
    body=['<mission>',f'  <name>{name}</name>',
          '  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>',
          *(['  <overrides>',*overrides,'  </overrides>'] if overrides else []),
          '  <resources>',*pool_,'  </resources>','  <constants>',*locs,'  </constants>',
          '  <requirements>',*reqs,'  </requirements>','  <constraints>','    <temporal-constraints>',*temporal,
          '    </temporal-constraints>']
    if model: body+=['    <model-constraints>',*model,'    </model-constraints>']
    body+=['  </constraints>','</mission>']
    text='\n'.join(body) if raw is None else raw
    header=['<?xml version="1.0"?>','<!-- SPDX-License-Identifier: BSD-3-Clause -->',
            f'<!-- redplan invalid mission: {desc} -->', None]
    lines=header+text.split('\n')
    line=None
    for i,l in enumerate(lines):
        if l is not None and l.startswith('@@'):
            assert line is None, name
            line=i+1; lines[i]=l[2:]
    assert line is not None, name
    lines[3]=f'<!-- expect-error: line {line}: {msg} -->'
    open(os.path.join(OUT,name+'.xml'),'w').write('\n'.join(lines)+'\n')

os.makedirs(OUT,exist_ok=True)
mission('unknown_agent_type','the pool names an agent type the organisation model does not have',
  "pool entry 'http://www.rock-robotics.org/2014/01/om-schema#Sherpaa' is not an agent type",
  pool_=['@@'+pool('Sherpaa',1),pool('Payload',2)],
  reqs=[req(0,'depot','t0','t1',[('Payload',2)]), req(1,'site','t2','t3',[('Payload',1)])])
mission('unknown_functionality','a requirement asks for a functionality the model does not have (typo)',
  "requirement 1 refers to unknown agent type or functionality 'http://www.rock-robotics.org/2014/01/om-schema#TranportProvider'",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'site','t2','t3',[('Payload',1),('TranportProvider',1)],mark_res=1)])
mission('unknown_location','a requirement is placed at a location that is not declared',
  "requirement 1 refers to unknown location 'crater'",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'crater','t2','t3',[('Payload',1)],mark_loc=True)])
mission('missing_timepoint','a requirement has no end timepoint',
  "requirement 1 has no end (<to>) timepoint",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'site','t2','t3',[('Payload',1)],mark_req=True,noto=True)])
mission('negative_cardinality','a requirement asks for a negative number of agents',
  "requirement 1 has a negative cardinality for 'Payload'",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'site','t2','t3',[('Payload',-1)],mark_res=0)])
mission('negative_pool_count','the pool declares a negative number of agents of a type',
  "agent type Payload has a negative pool count -2",
  pool_=[pool('SherpaTT',1),'@@'+pool('Payload',-2)],
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1)]), req(1,'site','t2','t3',[('SherpaTT',1)])])
mission('inverted_cardinality','minCardinality above maxCardinality',
  "requirement 1 has minCardinality 2 above maxCardinality 1 for 'Payload'",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'site','t2','t3',[('Payload',2,1)],mark_res=0)])
mission('merged_cardinality_conflict','two requirements with the same location and interval are merged and their bounds conflict',
  "requirement 2 is merged with requirement 1 (same location and interval) and together they ask for at least 2 but at most 1 Payload",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'site','t2','t3',[('Payload',0,1)]),
        req(2,'site','t2','t3',[('Payload',2)],mark_req=True)])
mission('duplicate_requirement_id','two requirements share an id',
  "requirement id 1 is used twice (first at line",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'site','t2','t3',[('Payload',1)]),
        req(1,'site','t4','t5',[('Payload',1)],mark_req=True)])
mission('duplicate_location','a location is declared twice',
  "location 'site' is declared twice (first at line",
  locs=[loc('depot',0,0),loc('site',500,0),'@@'+loc('site',600,0)])
mission('duplicate_pool_entry','an agent type appears twice in the pool',
  "agent type Payload appears twice in the pool (first at line",
  pool_=[pool('SherpaTT',1),pool('Payload',2),'@@'+pool('Payload',3)])
mission('zero_pool_count_for_required_type','a requirement needs an agent type whose pool count is 0',
  "requirement 1 requires 1 CoyoteIII but the pool count of CoyoteIII is 0",
  pool_=[pool('SherpaTT',1),pool('Payload',2),pool('CoyoteIII',0)],
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'site','t2','t3',[('Payload',1),('CoyoteIII',1)],mark_res=1)])
mission('required_type_not_in_pool','a requirement needs an agent type that is not in the pool at all',
  "requirement 1 requires agent type CREX, which has pool count 0 (it is not in the pool)",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'site','t2','t3',[('CREX',1)],mark_res=0)])
mission('empty_pool','every pool count is zero',
  "the agent pool is empty: every pool count is 0",
  pool_=['@@'+pool('SherpaTT',0),pool('Payload',0)],
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',0)]), req(1,'site','t2','t3',[('Payload',0)])])
mission('mixed_coordinate_kinds','one location is cartesian, another latitude/longitude',
  "location 'site' uses latitude/longitude coordinates but location 'depot' uses cartesian ones",
  locs=[loc('depot',0,0),'@@    <location><id>site</id><radius>moon</radius><latitude>-83.8</latitude><longitude>87.5</longitude></location>'])
mission('mixed_body_radii','two lat/long locations on different bodies',
  "location 'site' lies on body 'earth' but location 'depot' on 'moon'",
  locs=['    <location><id>depot</id><radius>moon</radius><latitude>-83.8</latitude><longitude>87.5</longitude></location>',
        '@@    <location><id>site</id><radius>earth</radius><latitude>-83.9</latitude><longitude>87.6</longitude></location>'])
mission('unknown_body_radius','a lat/long location on an unknown body',
  "location 'site' has unknown body radius 'mars' (expected moon or earth)",
  locs=['    <location><id>depot</id><radius>moon</radius><latitude>-83.8</latitude><longitude>87.5</longitude></location>',
        '@@    <location><id>site</id><radius>mars</radius><latitude>-83.9</latitude><longitude>87.6</longitude></location>'])
mission('not_a_number','a coordinate is not a number',
  "coordinate <x> of location 'site' 'east' is not a number",
  locs=[loc('depot',0,0),'@@    <location><id>site</id><x>east</x><y>0</y><z>0</z></location>'])
mission('missing_min_cardinality','a requirement resource without minCardinality',
  "requirement 1 resource 'http://www.rock-robotics.org/2014/01/om-schema#Payload' has no <minCardinality>",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]),
        '\n'.join(['    <requirement id="1">','      <spatial-requirement><location><id>site</id></location></spatial-requirement>',
                   '      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>','      <resource-requirement>',
                   f'@@        <resource><model>{S}Payload</model></resource>','      </resource-requirement>','    </requirement>'])])
mission('timepoint_cycle','the qualitative constraints order t2 before itself (t2 < t3 < t2)',
  "timepoint cycle:",
  temporal=['      <lessThan lval="t1" rval="t2"/>','@@      <greaterThan lval="t2" rval="t3"/>'])
mission('interval_end_before_start','a requirement interval runs backwards: to t1 is constrained before from t2',
  "timepoint cycle:",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]), req(1,'site','t2','t1b',[('Payload',1)])],
  temporal=['@@      <lessThan lval="t1b" rval="t2"/>'])
mission('empty_interval','a requirement starts and ends at the same timepoint',
  "requirement 1 ends at its start timepoint 't2'",
  reqs=[req(0,'depot','t0','t1',[('SherpaTT',1),('Payload',2)]),
        '\n'.join(['    <requirement id="1">','      <spatial-requirement><location><id>site</id></location></spatial-requirement>',
                   '@@      <temporal-requirement><from>t2</from><to>t2</to></temporal-requirement>','      <resource-requirement>',
                   f'        <resource><model>{S}Payload</model><minCardinality>1</minCardinality></resource>','      </resource-requirement>','    </requirement>'])])
mission('infeasible_durations','durations that cannot all hold: t1..t2 at most 100 s, t2..t3 at most 100 s, t1..t3 at least 500 s',
  "the duration constraints cannot all hold:",
  temporal=['      <lessThan lval="t1" rval="t2"/>','@@      <duration max="100"><from>t1</from><to>t2</to></duration>',
            '      <duration max="100"><from>t2</from><to>t3</to></duration>','      <duration min="500"><from>t1</from><to>t3</to></duration>'])
mission('duration_min_above_max','a duration whose minimum exceeds its maximum',
  "duration constraint t2..t3 has min 200 above max 100",
  temporal=['      <lessThan lval="t1" rval="t2"/>','@@      <duration min="200" max="100"><from>t2</from><to>t3</to></duration>'])
mission('distinct_contradiction','two timepoints are declared equal and distinct',
  "temporal constraint t1 distinct t2 contradicts the other constraints, which force them to be equal",
  temporal=['      <equals lval="t1" rval="t2"/>','@@      <distinct lval="t1" rval="t2"/>'])
mission('model_constraint_references_nothing','a model constraint with an empty requirement list',
  "model constraint all-distinct on Payload references no requirement or location",
  model=[f'@@      <all-distinct><model>{S}Payload</model><requirements></requirements></all-distinct>'])
mission('model_constraint_unknown_requirement','a model constraint names a requirement id that does not exist',
  "model constraint min-distinct refers to unknown requirement 7",
  model=[f'@@      <min-distinct value="1"><model>{S}Payload</model><requirements>0,7</requirements></min-distinct>'])
mission('model_constraint_unknown_model','a model constraint on a model that is not an agent type',
  "model constraint max-equal refers to 'http://www.rock-robotics.org/2014/01/om-schema#Payloads', which is not an agent type",
  model=[f'@@      <max-equal value="1"><model>{S}Payloads</model><requirements>0,1</requirements></max-equal>'])
mission('model_constraint_without_value','a valued model constraint without value attribute',
  "model constraint min-equal has no value attribute",
  model=[f'@@      <min-equal><model>{S}Payload</model><requirements>0,1</requirements></min-equal>'])
mission('override_unknown_subject','an override of a property of an unknown agent type',
  "override subject 'http://www.rock-robotics.org/2014/01/om-schema#Rover' is not an agent type",
  overrides=[f'@@    <override><subject>{S}Rover</subject><property>{S}transportCapacity</property><value>3</value></override>'])
mission('zero_velocity_override','an override gives a mobile agent type the nominal velocity 0',
  "mobile agent type SherpaTT gets nominalVelocity = 0 from this override",
  overrides=[f'@@    <override><subject>{S}SherpaTT</subject><property>{S}nominalVelocity</property><value>0</value></override>'])
mission('xml_syntax_error','a closing tag that does not match its opening tag',
  "XML syntax error: Start-end tags mismatch",
  locs=[loc('depot',0,0),'@@    <location><id>site</idd><x>500</x><y>0</y><z>0</z></location>'])
mission('wrong_root','the document element is not <mission>',
  "the root element is not <mission>", raw='@@<plan>\n  <name>not a mission</name>\n</plan>')
