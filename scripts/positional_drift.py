#!/usr/bin/env python3
"""Radial drift from positions: the median change of R of the same particles
between consecutive outputs of a run (dust and gas, and their difference),
beside the median of their stored radial velocities, in a band of R (AU).
R about the origin (the star stays within ~0.01 AU of it). h5py only.

  python3 scripts/positional_drift.py RUN_DIR R_LO_AU R_HI_AU
"""
import h5py, numpy as np, sys, glob, os
AU=1.495978707e13
def load(fn):
    f=h5py.File(fn,'r')
    u=f['Units'].attrs
    L=u.get('Unit length in cgs (U_L)', None)
    t=f['Header'].attrs['Time']
    d={}
    for k in ('PartType0','PartType3'):
        g=f[k]; d[k]=(g['ParticleIDs'][:],g['Coordinates'][:],g['Velocities'][:])
    s=f['Star']
    d['star']=s['Coordinates'][:] if 'Coordinates' in s else None
    return t,d,dict(u)
def rad(x,v):
    R=np.hypot(x[:,0],x[:,1]); vr=(x[:,0]*v[:,0]+x[:,1]*v[:,1])/R
    return R,vr
run=sys.argv[1]; lo,hi=float(sys.argv[2]),float(sys.argv[3])
files=sorted(glob.glob(os.path.join(run,'out0*.h5')))
snaps=[load(f) for f in files]
t0,d0,u=snaps[0]
Lc=1e2*AU  # code length 100 AU
Tc=1000/(2*np.pi)*3.15576e7
vc=Lc/Tc
rows=[]
for (ta,da,_),(tb,db,_) in zip(snaps[:-1],snaps[1:]):
    out=[]
    for k in ('PartType3','PartType0'):
        ia,xa,va=da[k]; ib,xb,vb=db[k]
        oa=np.argsort(ia); ob=np.argsort(ib)
        common=np.intersect1d(ia,ib)
        A=oa[np.searchsorted(ia[oa],common)]; B=ob[np.searchsorted(ib[ob],common)]
        Ra,vra=rad(xa[A],va[A]); Rb,vrb=rad(xb[B],vb[B])
        sel=(Ra>=lo/100)&(Ra<hi/100)
        pos=np.median((Rb-Ra)[sel])/(tb-ta)
        vel=np.median(0.5*(vra+vrb)[sel])
        out+= [pos*vc, vel*vc]
    rows.append(out)
    print(f"{ta*1000/(2*np.pi):7.0f}-{tb*1000/(2*np.pi):5.0f} yr  dust pos {out[0]:8.1f} vel {out[1]:8.1f}   gas pos {out[2]:8.1f} vel {out[3]:8.1f} cm/s   d-g pos {out[0]-out[2]:8.1f} vel {out[1]-out[3]:8.1f}")
r=np.array(rows)
print("mean d-g: pos %.1f vel %.1f cm/s"%((r[:,0]-r[:,2]).mean(),(r[:,1]-r[:,3]).mean()))
