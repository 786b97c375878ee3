// The page around the web build of slerpviz (app/web/web_main.cpp): checks for WebGL 2 before
// loading the program, turns the address's query into the program's flags, and joins the bar's
// controls to it: the file picker (files are copied into the program's file system and opened),
// the shipped lessons, downloads of what the program writes, and its status line.
'use strict';

(function () {
  const canvas = document.getElementById('canvas');
  const message = document.getElementById('message');
  const statusLine = document.getElementById('status');
  const lessons = document.getElementById('lessons');
  const filePicker = document.getElementById('file');

  function showMessage(text) {
    message.textContent = text;
    message.hidden = !text;
  }

  function setStatus(text, isError) {
    statusLine.textContent = text;
    statusLine.classList.toggle('error', !!isError);
  }

  // A test canvas of its own: asking the page's canvas would fix its context's attributes
  // before the program asks for its own.
  if (!document.createElement('canvas').getContext('webgl2')) {
    showMessage('slerpviz needs WebGL 2, and this browser does not offer it here. ' +
                'Try a current Firefox, Chrome, Edge or Safari, and check that hardware ' +
                'acceleration (or WebGL) is not turned off in its settings.');
    document.title = 'slerpviz: WebGL 2 is not available';
    window.slerpvizPage = { webgl2: false };
    return;
  }

  // The address's query as the window's flags: ?scene=lessons/q_vs_minus_q.json&h=0.5 is
  // `slerpviz --scene lessons/q_vs_minus_q.json --h 0.5`; paths are inside the packaged data
  // (the program's working folder), a flag without a value (?fullscreen) is a switch.
  const dataDir = '/share/slerpviz/'; // the packaged data, where an installed copy has it
  const inData = (path) => (path.startsWith('/') ? path : dataDir + path);
  const args = [];
  for (const [key, value] of new URLSearchParams(location.search)) {
    args.push('--' + key);
    if (value !== '') args.push(key === 'scene' || key === 'deck' ? inData(value) : value);
  }
  // No lesson asked for: the default lesson, as ./run.sh opens it on the desktop.
  if (!args.includes('--scene') && !args.includes('--deck')) args.push('--scene', inData('lessons/default.json'));
  const messages = []; // the program's stderr, the last few lines (shown when it cannot start)

  const page = {
    webgl2: true,
    framesDrawn: 0,
    downloads: [],   // {name, type, bytes} of each download, newest last (tests read these)
    status: { text: '', isError: false },
    ready: false,
  };
  window.slerpvizPage = page;

  // What the program writes for the user leaves as a download.
  function download(path, name, type) {
    const bytes = Module.FS.readFile(path);
    page.downloads.push({ name, type, bytes });
    const url = URL.createObjectURL(new Blob([bytes], { type }));
    const a = document.createElement('a');
    a.href = url;
    a.download = name;
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10000);
  }

  function open(path) {
    Module.ccall('slerpviz_web_open', 'number', ['string'], [path]);
  }
  page.open = open;

  var Module = {
    canvas,
    arguments: args,
    // The program's stdout (where a deck went, for scripts) and stderr (its messages; the
    // status line shows the ones the user needs) go to the console as information.
    print: (text) => console.log(text),
    printErr: (text) => {
      messages.push(text);
      if (messages.length > 5) messages.shift();
      console.info(text);
    },
    lastMessage: () => messages.join('\n'),
    onStatus: (text, isError) => {
      page.status = { text, isError };
      setStatus(text, isError);
    },
    onFailure: (text) => {
      showMessage(text);
      console.error(text);
    },
    onFrame: (n) => {
      page.framesDrawn = n;
      if (n === 1) showMessage('');
    },
    download,
    // --size: the canvas keeps that many device pixels instead of filling the page.
    fixSize: (w, h) => {
      const stage = document.getElementById('stage');
      stage.classList.add('fixed');
      canvas.style.width = w / devicePixelRatio + 'px';
      canvas.style.height = h / devicePixelRatio + 'px';
    },
    pickFile: () => filePicker.click(),
    toggleFullscreen: () => {
      if (document.fullscreenElement) document.exitFullscreen();
      else document.getElementById('stage').requestFullscreen().catch(() => {});
    },
    onRuntimeInitialized: () => {
      for (const dir of ['lessons']) {
        const names = Module.FS.readdir(dataDir + dir).filter((n) => n.endsWith('.json')).sort();
        for (const n of names) {
          const option = document.createElement('option');
          option.value = dataDir + dir + '/' + n;
          option.textContent = n.replace(/\.json$/, '').replace(/_/g, ' ');
          lessons.appendChild(option);
        }
      }
      const given = args.indexOf('--scene') >= 0 ? args.indexOf('--scene') : args.indexOf('--deck');
      lessons.value = given >= 0 ? args[given + 1] : '';
      page.ready = true;
    },
  };
  window.Module = Module;

  lessons.addEventListener('change', () => {
    open(lessons.value);
    canvas.focus();
  });
  filePicker.addEventListener('change', async () => {
    const file = filePicker.files[0];
    filePicker.value = '';
    if (!file) return;
    const bytes = new Uint8Array(await file.arrayBuffer());
    Module.FS.mkdirTree('/uploads');
    const path = '/uploads/' + file.name.replace(/[\/\0]/g, '_');
    Module.FS.writeFile(path, bytes);
    open(path);
    canvas.focus();
  });
  document.getElementById('save').addEventListener('click', () => {
    Module.ccall('slerpviz_web_save', 'number', [], []);
  });
  document.getElementById('shot').addEventListener('click', () => {
    Module.ccall('slerpviz_web_screenshot', 'number', [], []);
  });
  window.addEventListener('error', (e) => showMessage('slerpviz stopped: ' + e.message));

  const script = document.createElement('script');
  script.src = 'slerpviz.js';
  script.async = true;
  script.onerror = () => showMessage('slerpviz.js could not be loaded from the server.');
  document.body.appendChild(script);
})();
