#!/usr/bin/env python3
"""The momentum balance of a chute run's profile: syy against the weight
above (rho phi g cos theta integrated from y to the top) and -sxy against
its stream-wise part, every d_p of height (docs/rheology.md).

    python3 paper/rheology/stress_balance.py RUN_DIR THETA_DEG
"""
import csv, math, sys, json
d=sys.argv[1]; th=math.radians(float(sys.argv[2]))
rows=list(csv.DictReader(open(d+'/profile.csv')))
y=[float(r['y_m']) for r in rows]; phi=[float(r['phi']) for r in rows]; rho=[float(r['density']) for r in rows]
syy=[float(r['syy']) for r in rows]; sxy=[float(r['sxy']) for r in rows]
g=9.81
W=[0]*len(y)
for k in range(len(y)-2,-1,-1):
    W[k]=W[k+1]+0.5*(rho[k]*phi[k]+rho[k+1]*phi[k+1])*(y[k+1]-y[k])
dp=json.load(open(d+'/summary.json'))['inputs']['dp']
for k in range(0,len(y),10):
    if y[k]<-0.002: continue
    wn=W[k]*g*math.cos(th); wt=W[k]*g*math.sin(th)
    if wn < 1e-3*W[0]*g: break
    print(f"{y[k]/dp:6.2f} syy/weight {syy[k]/wn:.4f}  -sxy/wt {(-sxy[k]/wt):.4f} mu {float(rows[k]['mu']):.4f} I {float(rows[k]['inertial_number']):.4f} T {rows[k]['temperature_m2_s2']}")
