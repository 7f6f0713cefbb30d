/**
 * The casteljau playground: one store (the current easing and duration), one Scheduler on a
 * requestAnimationFrame clock, and the panels that read and edit them.
 */
import { documentTimelineClock } from 'casteljau/dom';
import { Scheduler } from 'casteljau/tween';
import { curveEditor } from './curve-editor';
import { pathsPanel } from './paths';
import { presetsGallery } from './presets-gallery';
import { preview } from './preview';
import { fromText, Store } from './state';
import { timingPanel } from './timing-panel';
import './style.css';

const store = new Store({ easing: fromText('ease-in-out', 'default'), duration: 1000 });

// requestAnimationFrame drives the scheduler; the time it reads is `document.timeline.currentTime`,
// the time line CSS transitions run on, so both boxes of the preview count time alike.
const scheduler = new Scheduler({
  clock: documentTimelineClock(),
  onError: (error) => console.error(error),
});

const app = document.getElementById('app');
if (!app) throw new Error('playground: no #app element');
app.append(
  curveEditor(store),
  preview(store, scheduler),
  timingPanel(store, scheduler),
  presetsGallery(store),
  pathsPanel(scheduler),
);
