export type {
  ApexOptions,
  ProjectileArc,
  ProjectileOptions,
  VelocityOptions,
} from './projectile';
export { projectileArc } from './projectile';
