#!/usr/bin/env python3
"""How much each cut of a variation jumps before and after `chaoreo-cli smooth` (docs/chaos.md,
"Covered transitions"): the largest per-frame change of any rotation channel (degrees) across
each chosen transition, for those with a fill of their own and those covered by another's fill,
and at the joins where the fills meet the variation.
   scripts/smooth_cut_steps.py VARIATION.bvh SMOOTHED.bvh SMOOTH.json   (keep-length smooth --json)
"""
import json,sys,statistics as st
def frames(path):
    lines=open(path).read().split('\n')
    i=[k for k,l in enumerate(lines) if l.strip().startswith('Frame Time')][0]
    return [[float(x) for x in l.split()] for l in lines[i+1:] if l.strip()]
v=frames(sys.argv[1]); s=frames(sys.argv[2]); j=json.load(open(sys.argv[3]))
def step(m,t):
    best=0
    for a,b in zip(m[t][3:],m[t-1][3:]):
        d=abs(a-b)%360; best=max(best,min(d,360-d))
    return best
fills=[(t['begin'],t['end'],t['index']) for t in j['transitions'] if t['filled']]
cuts=set(t['index'] for t in j['transitions'])
typ=sorted(step(v,f) for f in range(1,len(v)) if f not in cuts)
print('variation off cuts: median %.2f, p99 %.2f deg (largest channel change per frame)'%(st.median(typ),typ[int(.99*len(typ))]))
for kind in ('filled','covered'):
    vs=[];ss=[];outside=0
    for t in j['transitions']:
        if (kind=='filled')!=t['filled']: continue
        i=t['index']
        if kind=='covered' and not [f for f in fills if f[0]<i<f[1]]: outside+=1
        vs.append(step(v,i)); ss.append(step(s,i))
    print('%s %d (outside every fill: %d): step at the cut, variation median %.1f max %.1f -> smoothed median %.1f max %.1f'%(kind,len(vs),outside,st.median(vs),max(vs),st.median(ss),max(ss)))
bs=[];es=[]
for b,e,i in fills:
    bs.append(step(s,b)); es.append(step(s,e))
print('fill joins: into the fill median %.1f max %.1f; out of it median %.1f max %.1f'%(st.median(bs),max(bs),st.median(es),max(es)))
