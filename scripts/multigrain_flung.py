import h5py, numpy as np, sys
def load(d):
    out={}
    for fn in ['initial.h5','final.h5']:
        f=h5py.File(f'{d}/{fn}','r'); st=f['Star'].attrs['Position'] if 'Position' in f['Star'].attrs else np.zeros(3)
        res={}
        for t in ['PartType0','PartType3']:
            g=f[t]; x=g['Coordinates'][:]-st; res[t]=dict(id=g['ParticleIDs'][:], R=np.hypot(x[:,0],x[:,1])/0.01, sp=g['DustSpecies'][:])
        out[fn]=res
    return out
for d in sys.argv[1:]:
    o=load(d); line=[d[-16:]]
    a=o['initial.h5']['PartType3']; b=o['final.h5']['PartType3']
    ia={i:k for k,i in enumerate(a['id'])}
    idx=np.array([ia.get(i,-1) for i in b['id']]); ok=idx>=0
    R0=a['R'][idx[ok]]; R1=b['R'][ok]; sp=b['sp'][ok]
    for k in range(1,9):
        s=(sp==k)&(R0>10)&(R0<30)
        line.append('s%d med %.2f frac>1000AU %.3f'%(k,np.median(R1[s]-R0[s]), np.mean(R1[sp==k]>1000)))
    print(' | '.join(line))
