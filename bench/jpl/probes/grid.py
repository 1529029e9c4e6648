import csv, sys
# usage: grid.py CSV KB  -> markdown tables: jpl, swipl, ratio (set all)
f, kb = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(f)))
d = {}
for r in rows:
    if r['set'] != 'all': continue
    if r.get('kb', kb) not in (kb,): continue
    d[(r['backend'], int(r['persons']), int(r['objects']))] = float(r['median_ms'])
ps = sorted({k[1] for k in d}); os_ = sorted({k[2] for k in d})
def table(name, fn, fmt):
    print(f"\n{name}\n")
    print("| objects \\ persons | " + " | ".join(str(p) for p in ps) + " |")
    print("|---|" + "---:|" * len(ps))
    for o in os_:
        print(f"| {o} | " + " | ".join(fmt(fn(p, o)) for p in ps) + " |")
table("jpl", lambda p, o: d.get(('jpl', p, o)), lambda v: f"{v:.3f}")
table("swipl", lambda p, o: d.get(('swipl', p, o)), lambda v: f"{v:.3f}")
table("ratio", lambda p, o: d[('jpl', p, o)] / d[('swipl', p, o)], lambda v: f"{v:.2f}")
r = [d[('jpl', p, o)] / d[('swipl', p, o)] for p in ps for o in os_]
print("\nmax ratio %.2f, points > 1.2: %d of %d" % (max(r), sum(x > 1.2 for x in r), len(r)))
