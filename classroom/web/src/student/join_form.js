// Joining: the code and name from the address (`/?code=C&name=N` joins at once) or from the form.
// After joining the address carries both, so a reload joins again as the same user.
export function joinParamsFromUrl() {
  const params = new URLSearchParams(location.search);
  const code = (params.get('code') ?? '').trim();
  const name = (params.get('name') ?? '').trim();
  return code && name ? { code, name } : null;
}

export function showJoinForm(form, onJoin, message = '') {
  form.hidden = false;
  const params = new URLSearchParams(location.search);
  form.elements.code.value ||= params.get('code') ?? '';
  form.elements.name.value ||= params.get('name') ?? '';
  form.querySelector('.join-message').textContent = message;
  form.onsubmit = (event) => {
    event.preventDefault();
    const code = form.elements.code.value.trim();
    const name = form.elements.name.value.trim();
    if (!code || !name) {
      form.querySelector('.join-message').textContent = 'Enter the join code and your name.';
      return;
    }
    form.hidden = true;
    const url = new URL(location.href);
    url.searchParams.set('code', code);
    url.searchParams.set('name', name);
    history.replaceState(null, '', url);
    onJoin({ code, name });
  };
}
