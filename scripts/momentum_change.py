"""Change of total linear and angular momentum between two dustsph snapshots
(particles + star, with the star's accreted spin), relative to sum m|v|;
and the star against the barycentre. Usage: python3 scripts/momentum_change.py A.h5 B.h5"""
import h5py, numpy as np, sys
def state(fn):
    f = h5py.File(fn,'r')
    tot = np.zeros(3); s=0.0; L=np.zeros(3); mx=np.zeros(3); M=0.0
    # gas and dust; the star (also PartType4) from /Star, with its accreted spin
    for g in ('PartType0', 'PartType3'):
        if g in f:
            m = f[g]['Masses'][:]; v = f[g]['Velocities'][:]; x = f[g]['Coordinates'][:]
            tot += (m[:,None]*v).sum(0); s += (m*np.linalg.norm(v,axis=1)).sum()
            L += (m[:,None]*np.cross(x,v)).sum(0); mx += (m[:,None]*x).sum(0); M += m.sum()
    st = f['Star'].attrs
    ms, xs, vs = st['Mass'], st['Position'], st['Velocity']
    tot += ms*vs; L += ms*np.cross(xs,vs) + st['AccretedSpin']; mx += ms*xs; M += ms
    return tot, s, L, mx/M, xs, f['Header'].attrs['Time']
a = state(sys.argv[1]); b = state(sys.argv[2])
print("units: code (snapshot Coordinates/Velocities as stored)")
print("P0 =", a[0], " P1 =", b[0])
print("|dP| / sum m|v| (initial) = %.3e, (final) = %.3e" % (np.linalg.norm(b[0]-a[0])/a[1], np.linalg.norm(b[0]-a[0])/b[1]))
print("Lz0 = %.12e Lz1 = %.12e  dLz/Lz = %.3e" % (a[2][2], b[2][2], (b[2][2]-a[2][2])/a[2][2]))
print("barycentre moved", np.linalg.norm(b[3]-a[3]), "star - barycentre (final)", np.linalg.norm(b[4]-b[3]))
