// bench_retest_error: the measurement behind lib/triangle.glsl's re-test term (retestError): a CPU
// simulation of the shader's float Woop test (lib/triangle.glsl) on 4M random quads (scales
// 1e-4..1e4, offsets up to 1e3 x the scale, axis-aligned and general, grazing directions down to
// cos 1e-6), each origin placed by the barycentric point as surfaceAt places it. It prints the worst
// normal distance an origin would need to clear its own triangle and the quad's coplanar
// neighbour, in units of eps x S x max(1, L^2 / 4A) (S: spread along the ray's dominant axis;
// L: largest coordinate distance from p to a vertex; A: area); the shader's term must not be
// below it (bench/results.md has the figure it printed).
// Build with and without -ffp-contract=fast to see fused multiply-adds. Run: build/tools/bench_retest_error
// How far off its own plane must a ray origin be so that Woop's float test never re-hits the
// triangle (or its coplanar quad neighbour)? Measures computed t * |cos| / (eps * L) for origins
// exactly on the plane (the normal-distance equivalent of the t error), L = max |v_i - p|_inf.
#include <cmath>
#include <cstdio>
#include <random>
#include <algorithm>
struct V { float x, y, z; float& operator[](int i){return i==0?x:i==1?y:z;} float operator[](int i) const {return i==0?x:i==1?y:z;} };
V sub(V a, V b){return {a.x-b.x,a.y-b.y,a.z-b.z};}
bool woop(V org, V dir, V v0, V v1, V v2, float& t) {
  V ad{std::fabs(dir.x),std::fabs(dir.y),std::fabs(dir.z)};
  int kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
  int kx = kz == 2 ? 0 : kz + 1; int ky = kx == 2 ? 0 : kx + 1;
  if (dir[kz] < 0) std::swap(kx, ky);
  float sx = dir[kx]/dir[kz], sy = dir[ky]/dir[kz], sz = 1.0f/dir[kz];
  V a = sub(v0,org), b = sub(v1,org), c = sub(v2,org);
  float ax = a[kx]-sx*a[kz], ay = a[ky]-sy*a[kz];
  float bx = b[kx]-sx*b[kz], by = b[ky]-sy*b[kz];
  float cx = c[kx]-sx*c[kz], cy = c[ky]-sy*c[kz];
  float u = cx*by-cy*bx, v = ax*cy-ay*cx, w = bx*ay-by*ax;
  if ((u<0||v<0||w<0)&&(u>0||v>0||w>0)) return false;
  float det = u+v+w; if (det==0) return false;
  float ts = u*sz*a[kz]+v*sz*b[kz]+w*sz*c[kz];
  t = ts/det; return true;
}
int main() {
  std::mt19937 rng(1); std::uniform_real_distribution<double> U(0,1);
  double worst = 0, worstSliver = 0, worstH = 0; long hits = 0, n = 0;
  for (int it = 0; it < 4000000; ++it) {
    double scale = std::pow(10.0, U(rng)*8-4);
    double off = (it%3==0) ? 0 : std::pow(10.0, U(rng)*6-3)*scale*(U(rng)<0.5?-1:1);
    // a quad: corner, two edges, random orientation; sometimes axis aligned
    auto rv=[&](){ return V{float(U(rng)*2-1),float(U(rng)*2-1),float(U(rng)*2-1)}; };
    V e1 = rv(), e2 = rv();
    if (it%4==0) { e1 = {float(U(rng)),0,0}; e2 = {0,float(U(rng)),0}; }
    V c0{float(off+scale*(U(rng)*2-1)), float(off+scale*(U(rng)*2-1)), float(off*0.5)};
    V v0 = c0, v1{float(c0.x+scale*e1.x),float(c0.y+scale*e1.y),float(c0.z+scale*e1.z)};
    V v2{float(c0.x+scale*e2.x),float(c0.y+scale*e2.y),float(c0.z+scale*e2.z)};
    V v3{float(double(v1.x)+v2.x-v0.x), float(double(v1.y)+v2.y-v0.y), float(double(v1.z)+v2.z-v0.z)};
    double b1 = U(rng), b2 = U(rng); if (b1+b2>1){b1=1-b1;b2=1-b2;}
    float fb1=b1, fb2=b2, fb0 = 1.0f - fb1 - fb2;
    V p{fb0*v0.x+fb1*v1.x+fb2*v2.x, fb0*v0.y+fb1*v1.y+fb2*v2.y, fb0*v0.z+fb1*v1.z+fb2*v2.z};
    // normal in double
    double ux=double(v1.x)-v0.x, uy=double(v1.y)-v0.y, uz=double(v1.z)-v0.z, wx=double(v2.x)-v0.x, wy=double(v2.y)-v0.y, wz=double(v2.z)-v0.z;
    double nx=uy*wz-uz*wy, ny=uz*wx-ux*wz, nz=ux*wy-uy*wx; double nl=std::sqrt(nx*nx+ny*ny+nz*nz);
    if (nl == 0) continue;
    nx/=nl; ny/=nl; nz/=nl; double area = nl/2;
    // direction leaving to the +n side, including grazing
    double cz = std::pow(U(rng), 4) ; // many grazing
    if (cz < 1e-6) cz = 1e-6;
    // random tangent
    double tx, ty, tz; { double rx=U(rng)-0.5, ry=U(rng)-0.5, rz=U(rng)-0.5; double d=rx*nx+ry*ny+rz*nz; rx-=d*nx; ry-=d*ny; rz-=d*nz; double l=std::sqrt(rx*rx+ry*ry+rz*rz); tx=rx/l; ty=ry/l; tz=rz/l; }
    double s = std::sqrt(1-cz*cz);
    V dir{float(cz*nx+s*tx), float(cz*ny+s*ty), float(cz*nz+s*tz)};
    double L = 0; for (V v : {v0,v1,v2}) L = std::max({L, std::fabs(double(v.x)-p.x), std::fabs(double(v.y)-p.y), std::fabs(double(v.z)-p.z)});
    // plane distance error of p itself (double)
    double h = (double(p.x)-v0.x)*nx+(double(p.y)-v0.y)*ny+(double(p.z)-v0.z)*nz;
    const double eps = 1.0/16777216;
    { double sa = 0; for (int k=0;k<3;++k){ double c = std::fabs(fb0*v0[k])+std::fabs(fb1*v1[k])+std::fabs(fb2*v2[k]); double nk = k==0?nx:k==1?ny:nz; sa += std::fabs(nk)*(c + std::fabs(v0[k])); } worstH = std::max(worstH, std::fabs(h)/(eps*sa)); }
    for (int tri = 0; tri < 2; ++tri) {
      float t; bool hit = tri==0 ? woop(p, dir, v0, v1, v2, t) : woop(p, dir, v1, v3, v2, t);
      ++n;
      if (hit && t > 0) {
        ++hits;
        // normal distance the origin would need: t * cos (+ h if p lies below)
        double need = t * cz + h;
        double spread = 0; { V ad{std::fabs(dir.x),std::fabs(dir.y),std::fabs(dir.z)}; int kz = ad.x > ad.y ? (ad.x > ad.z ? 0 : 2) : (ad.y > ad.z ? 1 : 2);
          double lo = std::min({double(v0[kz]),double(v1[kz]),double(v2[kz])}), hi = std::max({double(v0[kz]),double(v1[kz]),double(v2[kz])}); spread = hi - lo; }
        double sl = std::max(1.0, L*L/(4*area)); double r = std::max(0.0, need - 16*eps*std::fabs(h)) / (eps * spread * sl + 1e-300);
        worst = std::max(worst, r);
        worstSliver = std::max(worstSliver, std::max(0.0, need - 16*eps*std::fabs(h)) / (eps * L * sl + 1e-300));
      }
    }
  }
  std::printf("worst |h|/(eps dot(|n|, sum|b v| + |v0|)) %.2f\n", worstH); std::printf("triangle tests %ld, self-hits %ld: worst need / (eps S max(1, L^2/4A)) %.2f (bound used: 32); with L in place of S %.2f\n", n, hits, worst, worstSliver);
}
